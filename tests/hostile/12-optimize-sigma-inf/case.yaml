description: "optimize --sigma inf is a usage error naming the option and the value"
args: ["optimize", "machine.yaml", "--sigma", "inf", "--out", "out"]
exit: 2
output_lines: 1
stderr: ["--sigma: expected a number above 0 and at most 5, got inf"]
absent: ["out"]
