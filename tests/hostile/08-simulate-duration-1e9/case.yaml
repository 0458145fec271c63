description: "simulate --duration 1e9 (it ran for ever) is a usage error naming the cap"
args: ["simulate", "machine.yaml", "--duration", "1e9", "--out", "out"]
exit: 2
output_lines: 1
stderr: ["--duration: expected from 0.01 to 3600 s, got '1e9'"]
absent: ["out"]
