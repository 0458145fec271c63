description: "a holding torque of 5.89e+299 N m (gravity 1e300) is shown in three digits, not as a 300-digit number"
args: ["validate", "machine.yaml"]
exit: 1
rule: "feasibility.torque-limit"
stdout: ["needs 5.89e+299 N m at each knee"]
not_stdout: ["0000000000"]
output_lines: 2
