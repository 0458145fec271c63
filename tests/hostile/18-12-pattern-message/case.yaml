description: "a package name the schema's pattern refuses is said in words ('must be a Python package name'), never 'must be match the pattern' or a regular expression"
args: ["validate", "--no-feasibility", "machine.yaml"]
exit: 1
rule: "schema.pattern"
line: "machine.yaml:6"
stdout: ["'model.package' must be a Python package name"]
not_stdout: ["must be match", "[A-Za-z_]"]
output_lines: 2
