description: "a thigh of 1e300 kg compiles only with MuJoCo's singular-inertia warning (once printed raw): one located error instead"
args: ["validate", "--no-feasibility", "machine.yaml"]
exit: 1
rule: "semantics.model"
line: "machine.yaml:5"
stdout: ["compiles with MuJoCo's warning"]
output_lines: 2
