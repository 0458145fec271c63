description: gains of 1e-300 and the extreme valid gains and durations (10000, 0.01 s, 3600 s) pass the schema, and the feasibility check runs to its findings without a crash
args: [validate, machine.yaml]
exit: 1
timeout: 20
findings:
  - {rule: feasibility.transition-too-fast, line: "machine.yaml:11"}
  - {rule: feasibility.pd-settling, line: "machine.yaml:16"}
  - {rule: semantics.unit, line: "machine.yaml:14"}  # 3600 s looks like milliseconds: a warning
stdout: ["1 file checked: 1 error, 2 warnings"]
