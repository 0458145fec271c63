description: "a checkpoint that is '[]' is one clear error (the whole file is the wrong shape), the folder untouched"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
rule: "schema.type"
stderr: ["the file: expected a mapping"]
