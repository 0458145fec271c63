description: pushes with any sideways component on a planar model (biped2d has no lateral degree of freedom) are located errors before any run, not a force on a joint that does not exist
args: [simulate, machine.yaml, --scenario, scenario.yaml, --duration, "0.5", --out, out]
exit: 1
findings:
  - {rule: scenario.push-planar, line: "scenario.yaml:5"}
  - {rule: scenario.push-planar, line: "scenario.yaml:6"}
stderr: ["model 'biped2d' is planar"]
absent: [out]
