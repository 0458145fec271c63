description: a segment naming a directory says it is a directory, not "not found"
args: [validate, --no-feasibility, composite.yaml]
setup: [directory: walks.yaml]
exit: 1
rule: composite.not-a-file
line: composite.yaml:7
stdout: ["machine file 'walks.yaml' is a directory, not a file"]
not_stdout: ["not found"]
