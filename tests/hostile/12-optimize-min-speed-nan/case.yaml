description: "optimize --min-speed nan is a usage error naming the option and the value"
args: ["optimize", "machine.yaml", "--min-speed", "nan", "--out", "out"]
exit: 2
output_lines: 1
stderr: ["--min-speed: expected a number from 0 to 10 m/s, got nan"]
absent: ["out"]
