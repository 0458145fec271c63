description: "simulate --duration 1e308 (an OverflowError) is a usage error naming the cap"
args: ["simulate", "machine.yaml", "--duration", "1e308", "--out", "out"]
exit: 2
output_lines: 1
stderr: ["--duration: expected from 0.01 to 3600 s, got '1e308'"]
absent: ["out"]
