description: a 1e308 N push (reported as "no fall, 0.92 m" before) is refused at its line before any run; built in code past the schema, the interpreter reports the blow-up as a "diverged" fall (tests/test_divergence.py)
args: [simulate, machine.yaml, --scenario, scenario.yaml, --duration, "0.5", --out, out]
exit: 1
rule: schema.maximum
line: scenario.yaml:5
stderr: ["'force' of pushes[0] must be <= 10000; got 1e+308"]
absent: [out]
