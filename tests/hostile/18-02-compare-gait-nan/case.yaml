description: "a NaN among the gait's human figures (gait.human.thigh.r) is refused by the reader in one line, before any figure is read"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["run/metrics.json' is not JSON (NaN is not a JSON number)"]
output_lines: 1
absent: [out]
