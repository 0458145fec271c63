description: "a 400-digit integer as distance_m is refused by the reader in one line"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["run/metrics.json' is not JSON (an integer of 400 digits; at most 100 are read)"]
output_lines: 1
absent: [out]
