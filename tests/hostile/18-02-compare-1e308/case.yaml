description: "an effort of 1e308 (inf once divided by a tiny distance) is refused by its bound in one line"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["'sum_abs_joint_velocity' must be a number from 0 to 1e+12, got 1e+308"]
output_lines: 1
absent: [out]
