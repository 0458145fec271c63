description: "view --speed nan is a usage error, display or not"
args: ["view", "machine.yaml", "--speed", "nan"]
exit: 2
output_lines: 1
stderr: ["--speed: expected a number above 0 and at most 100, got nan"]
absent: ["out"]
