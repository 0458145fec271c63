description: "a checkpoint's search name with escape codes and a newline is shown escaped in the refusal, on one line"
args: ["optimize", "machine.yaml", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 2
output_lines: 1
stderr: ["machine 'stand\\x1b[2J\\r\\nfsmtool optimize: error: forged' (this run: 'stand')"]
not_stderr: ["\x1b", "\r"]
