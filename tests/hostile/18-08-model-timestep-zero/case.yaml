description: "an MJCF's own <option timestep=\"0\"> (was a ZeroDivisionError in the run) is refused at model:, with the bounds of physics: timestep"
args: ["validate", "--no-feasibility", "machine.yaml"]
exit: 1
rule: "semantics.model"
line: "machine.yaml:5"
stdout: ["own timestep 0 s", "[0.0001, 0.01] s"]
