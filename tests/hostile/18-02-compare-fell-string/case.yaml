description: "fell: \"no\" (a string, not false) is refused in one line naming the key and the value"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["'fell' must be true or false, got 'no'"]
output_lines: 1
absent: [out]
