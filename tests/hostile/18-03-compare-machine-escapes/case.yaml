description: "metrics.json's machine holding ESC, BEL and a newline (printed raw in compare's summary) is refused as no plain name, quoted escaped, in one line"
args: [compare, run, run, --out, out]
exit: 2
stderr: ["'machine' must be a plain name", "got 'walk\\x1b]0;pwned\\x07\\nwalk.yaml:2:2: error: forged'"]
not_stderr: ["\x1b", "\x07", "\nwalk.yaml"]
output_lines: 1
absent: [out]
