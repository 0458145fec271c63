description: gains of 1e-300 and the extreme valid gains and durations (10000, 0.01 s, 3600 s) pass the schema, and the feasibility check runs to its findings without a crash
args: [validate, machine.yaml]
exit: 1
timeout: 20
findings:
  - {rule: feasibility.transition-too-fast, line: "machine.yaml:11"}
  - {rule: feasibility.pd-settling, line: "machine.yaml:16"}
  - {rule: semantics.unit, line: "machine.yaml:14"}  # 3600 s looks like milliseconds: a warning
  # the extreme valid gains are warned about where they are written (issue 21): kp 10000 saturates the
  # knee's 500 N m motor, kd 1000 at the 0.5 ms step is beyond the explicit integrator's bound
  - {rule: feasibility.gain-saturation, line: "machine.yaml:7"}
  - {rule: feasibility.gain-unstable, line: "machine.yaml:8"}
stdout: ["1 file checked: 1 error, 4 warnings"]
