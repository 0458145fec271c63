description: "a model inside every bound whose run diverges at its first step (gravity 1e300) is a fall with its reason, not a crash or 'no fall'"
args: ["simulate", "machine.yaml", "--duration", "0.5", "--no-report", "--no-feasibility", "--out", "out"]
exit: 0
outputs: ["out"]
stdout: ["FELL at 0.00 s", "diverged"]
exists: ["out/metrics.json"]
