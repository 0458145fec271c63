description: "optimize --seed -1 is a usage error naming the option and the value"
args: ["optimize", "machine.yaml", "--seed", "-1", "--out", "out"]
exit: 2
output_lines: 1
stderr: ["--seed: expected an integer from 0 to 4294967295, got -1"]
absent: ["out"]
