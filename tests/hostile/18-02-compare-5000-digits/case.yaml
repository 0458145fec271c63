description: "a 5000-digit number in metrics.json is refused by the reader in one line (Python's 4300-digit limit is never reached)"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["run/metrics.json' is not JSON (an integer of 5000 digits; at most 100 are read)"]
output_lines: 1
absent: [out]
