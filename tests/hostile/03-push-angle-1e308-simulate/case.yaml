description: a push at 1e308 degrees is refused at its line before any run (a full turn either way at most)
args: [simulate, machine.yaml, --scenario, scenario.yaml, --duration, "0.5", --out, out]
exit: 1
rule: schema.maximum
line: scenario.yaml:5
stderr: ["'angle' of pushes[0] must be <= 360; got 1e+308"]
absent: [out]
