description: push forces .inf, .nan and -1e308 are each refused at their own line (inf crashed after metrics.json)
args: [validate, scenario.yaml]
exit: 1
findings:
  - {rule: schema.maximum, line: "scenario.yaml:5"}
  - {rule: schema.not-finite, line: "scenario.yaml:6"}
  - {rule: schema.minimum, line: "scenario.yaml:7"}
