description: "simulated_s: \"10\" (a string) is refused in one line naming the key and the value"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["'simulated_s' must be a number from 0 to 3600, got '10'"]
output_lines: 1
absent: [out]
