description: "view --duration 1e9 is a usage error, display or not"
args: ["view", "machine.yaml", "--duration", "1e9"]
exit: 2
output_lines: 1
stderr: ["--duration: expected from 0.01 to 3600 s, got '1e9'"]
absent: ["out"]
