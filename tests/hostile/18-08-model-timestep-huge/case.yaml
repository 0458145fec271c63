description: "an MJCF's own timestep of 10 s (was '2.0 s simulated, no fall' after one step) is refused at model:"
args: ["simulate", "machine.yaml", "--duration", "0.5", "--no-report", "--out", "out"]
exit: 1
stderr: ["own timestep 10 s"]
absent: ["out"]
