description: "optimize --duration inf (an OverflowError) is a usage error"
args: ["optimize", "machine.yaml", "--duration", "inf", "--out", "out"]
exit: 2
output_lines: 1
stderr: ["--duration: expected a positive number of seconds, got 'inf'"]
absent: ["out"]
