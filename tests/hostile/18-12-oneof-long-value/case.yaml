description: "a checkpoint value that is none of a oneOf's forms is quoted shortened like every value (60 characters), not in jsonschema's full repr of 200 '['"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
rule: "schema.one-of"
stderr: ["'flags.scenario' is none of the forms it may take; got string '[[[[", "(200 characters)"]
not_stderr: ["[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["]
