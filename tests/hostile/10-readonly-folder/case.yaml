description: "simulate into an empty read-only folder is refused before simulating, in one line"
args: ["simulate", "machine.yaml", "--duration", "0.2", "--out", "ro"]
exit: 2
output_lines: 1
setup: [{"readonly_dir": "ro"}]
stderr: ["cannot replace output folder 'ro': no permission to write in it"]
