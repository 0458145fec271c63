description: "a run that fell with no simulated_s (nor fall_time_s) is refused in one line naming the key"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["run/metrics.json' lacks 'simulated_s'"]
output_lines: 1
absent: [out]
