description: "a checkpoint whose CMA-ES state is a pickle that runs 'touch pwned' is refused by the schema, naming the key; nothing runs, nothing is written"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
rule: "schema.type"
stderr: ["'state.cma': expected a mapping"]
not_stderr: ["Traceback"]
absent: ["pwned"]
