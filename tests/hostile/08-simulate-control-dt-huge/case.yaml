description: "simulate --control-dt 1e308 is a usage error naming its bound"
args: ["simulate", "machine.yaml", "--duration", "0.2", "--control-dt", "1e308", "--out", "out"]
exit: 2
output_lines: 1
stderr: ["--control-dt: expected from 0 to 0.01 s, got '1e308'"]
absent: ["out"]
