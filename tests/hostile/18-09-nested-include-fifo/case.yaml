description: "an <include> inside an include naming a FIFO beside it (MuJoCo looks beside the including file too) is refused before MuJoCo reads it"
args: ["validate", "--no-feasibility", "machine.yaml"]
exit: 1
rule: "semantics.model"
line: "machine.yaml:5"
stdout: ["names the file 'deep.xml' in its <include>, which is a named pipe (FIFO), not a file"]
output_lines: 2
setup: [{"fifo": "sub/deep.xml"}]
timeout: 20
