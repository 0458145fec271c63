description: a segment file holding a NUL byte gets its finding at its own line and one at the segment's line
args: [validate, --no-feasibility, composite.yaml]
exit: 1
findings:
  - {rule: yaml.syntax, line: "nul.yaml:2"}
  - {rule: composite.invalid-machine, line: "composite.yaml:7"}
