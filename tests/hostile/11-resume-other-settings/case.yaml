description: "a resume with another duration, seed and population is refused naming each, old and new; nothing is written"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "4", "--duration", "0.3", "--seed", "1", "--generations", "2", "--out", "o", "--resume"]
exit: 2
output_lines: 1
stderr: ["--population 2 (this run: 4)", "--duration 0.2 (this run: 0.3)", "--seed 0 (this run: 1)"]
