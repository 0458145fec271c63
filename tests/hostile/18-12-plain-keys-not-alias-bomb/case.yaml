description: "a file of 6000 plain keys (12 000 nodes, no alias) is refused as too large without being called an alias bomb"
args: ["validate", "--no-feasibility", "machine.yaml"]
exit: 1
rule: "yaml.too-large"
stdout: ["has more than 10000 nodes"]
not_stdout: ["alias"]
output_lines: 2
