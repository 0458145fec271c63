description: simulate with a push every 1e-6 s answers at once with the scenario's findings (it looped for ever)
args: [simulate, machine.yaml, --scenario, scenario.yaml, --duration, "0.5", --out, out]
exit: 1
findings:
  - {rule: schema.minimum, line: "scenario.yaml:7"}
  - {rule: schema.minimum, line: "scenario.yaml:8"}
absent: [out]
