description: "optimize into a read-only place is refused before the baseline run, in one line"
args: ["optimize", "machine.yaml", "--population", "2", "--duration", "0.2", "--generations", "1", "--out", "ro/opt"]
exit: 2
output_lines: 1
setup: [{"readonly_dir": "ro"}]
stderr: ["cannot write in output folder 'ro/opt'"]
not_stderr: ["baseline"]
