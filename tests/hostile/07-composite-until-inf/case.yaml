description: composite until 1e308 and .inf are refused at their lines (OverflowError before)
args: [validate, composite.yaml]
exit: 1
findings:
  - {rule: schema.maximum, line: "composite.yaml:6"}
  - {rule: schema.maximum, line: "composite.yaml:8"}
