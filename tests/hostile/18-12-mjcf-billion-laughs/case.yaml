description: "a billion-laughs MJCF (gave \"joint ... not in model; available: \" with an empty list) is refused for its entity declarations, before anything expands them"
args: ["validate", "--no-feasibility", "machine.yaml"]
exit: 1
rule: "semantics.model"
line: "machine.yaml:5"
stdout: ["declares XML entities"]
not_stdout: ["available: "]
output_lines: 2
