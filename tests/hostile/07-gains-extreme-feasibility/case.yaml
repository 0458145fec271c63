description: kp/kd and durations of 1e308 are refused at their lines, with the feasibility check on (OverflowError in pd.py before)
args: [validate, machine.yaml]
exit: 1
findings:
  - {rule: schema.maximum, line: "machine.yaml:4"}
  - {rule: schema.maximum, line: "machine.yaml:5"}
  - {rule: schema.maximum, line: "machine.yaml:10"}
  - {rule: schema.minimum, line: "machine.yaml:13"}
