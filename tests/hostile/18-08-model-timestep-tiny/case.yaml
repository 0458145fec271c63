description: "an MJCF's own timestep of 1e-9 s (a run of 5e8 steps: a hang) is refused before anything is simulated"
args: ["simulate", "machine.yaml", "--duration", "0.5", "--no-report", "--out", "out"]
exit: 1
stderr: ["own timestep 1e-09 s"]
absent: ["out"]
