description: a 400-character value is quoted shortened to 60 characters with its length; an over-long state name is a finding
args: [validate, --no-feasibility, machine.yaml]
exit: 1
findings:
  - {rule: schema.enum, line: "machine.yaml:3"}
  - {rule: schema.max-length, line: "machine.yaml:9"}
stdout: ["'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx'... (400 characters)"]
not_stdout: ["xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"]
