description: "--control-dt 1e-300 (no multiple of any timestep) is a usage error, exit 2 (was 1), before any folder is made"
args: ["simulate", "machine.yaml", "--duration", "0.2", "--control-dt", "1e-300", "--out", "out"]
exit: 2
stderr: ["not a positive multiple of the physics timestep", "--control-dt"]
output_lines: 1
absent: ["out"]
