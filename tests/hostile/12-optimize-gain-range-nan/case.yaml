description: "optimize --gain-range nan is a usage error naming the option and the value"
args: ["optimize", "machine.yaml", "--gain-range", "nan", "--out", "out"]
exit: 2
output_lines: 1
stderr: ["--gain-range: expected a number above 1 and at most 100, got nan"]
absent: ["out"]
