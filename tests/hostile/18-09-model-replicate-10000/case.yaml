description: "a 40-line MJCF whose <replicate>s build 10 000 jointed bodies (MuJoCo alone took seconds to parse, validation 100 s) is refused from a count of its elements before MuJoCo parses it"
args: ["validate", "--no-feasibility", "machine.yaml"]
exit: 1
rule: "semantics.model"
line: "machine.yaml:5"
stdout: ["builds more than 5000 elements"]
output_lines: 2
