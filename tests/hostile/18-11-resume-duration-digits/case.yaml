description: "a resume with --duration 0.2000001 against a search of 0.2 names both values with the digits that tell them apart"
args: ["optimize", "machine.yaml", "--population", "2", "--duration", "0.2000001", "--generations", "2", "--out", "o", "--resume"]
exit: 2
output_lines: 1
stderr: ["--duration 0.2 (this run: 0.2000001)"]
