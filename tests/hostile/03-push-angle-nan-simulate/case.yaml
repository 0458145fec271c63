description: a push at nan degrees is refused at its line before any run, never a nan force in the physics
args: [simulate, machine.yaml, --scenario, scenario.yaml, --duration, "0.5", --out, out]
exit: 1
rule: schema.not-finite
line: scenario.yaml:5
stderr: ["'angle' of pushes[0] is nan"]
absent: [out]
