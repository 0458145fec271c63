description: "a state name holding a newline, ESC and BEL (a forged error line, a terminal title) is refused by the state-name pattern at its line, quoted escaped; nothing raw reaches the terminal"
args: [simulate, --no-feasibility, --no-report, --duration, "0.2", walk.yaml, --out, out]
exit: 1
rule: schema.pattern
line: walk.yaml:25
stderr: ["must be a plain state name", "got string 'lift\\nwalk.yaml:2:2: error: forged\\x1b]0;pwned\\x07'"]
not_stderr: ["\nwalk.yaml:2:2", "\x1b", "\x07"]
not_stdout: ["\x1b", "\x07"]
absent: [out]
