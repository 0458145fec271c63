description: "an <include> that is a named pipe (hung MuJoCo's parser: only the top-level path was checked) is refused before MuJoCo reads it, at model:"
args: ["validate", "--no-feasibility", "machine.yaml"]
exit: 1
rule: "semantics.model"
line: "machine.yaml:5"
stdout: ["names the file 'parts.xml' in its <include>, which is a named pipe (FIFO), not a file"]
output_lines: 2
setup: [{"fifo": "parts.xml"}]
timeout: 20
