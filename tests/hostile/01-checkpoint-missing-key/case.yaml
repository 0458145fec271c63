description: "a checkpoint without 'state.generation' is refused naming the key"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
rule: "schema.required"
stderr: ["missing required key 'generation' in 'state'"]
