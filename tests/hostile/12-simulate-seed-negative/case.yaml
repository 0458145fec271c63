description: "simulate --seed -1 with a start-noise scenario (a numpy ValueError) is a usage error"
args: ["simulate", "machine.yaml", "--scenario", "scenario.yaml", "--seed", "-1", "--out", "out"]
exit: 2
output_lines: 1
stderr: ["--seed: expected an integer from 0 to 4294967295, got -1"]
absent: ["out"]
