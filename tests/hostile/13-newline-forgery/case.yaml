description: a key, a value, a state name and a next holding newlines, CR and escape codes cannot forge a finding line; each is quoted escaped
args: [validate, --no-feasibility, machine.yaml]
exit: 1
findings:
  - {rule: schema.unknown-key, line: "machine.yaml:8"}
  - {rule: schema.enum, line: "machine.yaml:9"}
  - {rule: schema.pattern, line: "machine.yaml:11"}
  - {rule: schema.pattern, line: "machine.yaml:14"}
stdout: ["'bad\\nmachine.yaml:1:1: error: forged by a key [x]'", "'degrees\\nmachine.yaml:1:1: error: forged by a value"]
not_stdout: ["\nmachine.yaml:1:1", "\r", "\x1b"]
output_lines: 5
