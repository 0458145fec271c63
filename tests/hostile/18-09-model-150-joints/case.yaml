description: "a model of 159 jointed bodies (feasibility's symbolic model grew past minutes, the 10 000-joint one took 100 s) is refused before MuJoCo compiles it"
args: ["validate", "machine.yaml"]
exit: 1
rule: "semantics.model"
line: "machine.yaml:5"
stdout: ["builds more than 100 joints"]
output_lines: 2
