description: a machine named "../../escaped" is refused by the schema at the name's line (a name is never a path)
args: [validate, --no-feasibility, machine.yaml]
exit: 1
rule: schema.pattern
line: machine.yaml:2
stdout: ["'name' must be a plain name"]
