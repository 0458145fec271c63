description: "simulate into a folder inside a read-only one is refused before simulating, in one line"
args: ["simulate", "machine.yaml", "--duration", "0.2", "--out", "ro/run"]
exit: 2
output_lines: 1
setup: [{"readonly_dir": "ro"}]
stderr: ["cannot create output folder 'ro/run'"]
not_stdout: ["simulated"]
