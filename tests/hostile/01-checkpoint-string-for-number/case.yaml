description: "a string where the checkpoint holds a number is refused naming the key and the value"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
rule: "schema.type"
stderr: ["'state.sigma': expected a number, got string '0.3'"]
