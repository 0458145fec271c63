description: "a segment naming a missing file in another folder does not list that folder's file names (it listed every *.yaml there, with a 'did you mean' among them)"
args: ["validate", "--no-feasibility", "c/composite.yaml"]
exit: 1
rule: "composite.missing-machine"
line: "c/composite.yaml:7"
not_stdout: ["diary-2025", "salary", "files there"]
output_lines: 2
