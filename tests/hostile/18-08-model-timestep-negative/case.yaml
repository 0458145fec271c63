description: "an MJCF's own negative timestep (was 'sizes out of range' from the native step) is refused at model:"
args: ["simulate", "machine.yaml", "--duration", "0.5", "--no-report", "--out", "out"]
exit: 1
stderr: ["own timestep -0.001 s"]
absent: ["out"]
