description: "fsmtool-run.json's verb holding ESC, BEL and a newline is quoted escaped in the one refusal line (it was printed raw)"
args: [compare, run, run, --out, out]
exit: 2
stderr: ["is a folder of 'fsmtool x\\x1b]0;pwned\\x07\\nrun/metrics.json:1:1: error: forged', not of a simulation"]
not_stderr: ["\x1b", "\x07", "\nrun/metrics.json"]
output_lines: 1
absent: [out]
