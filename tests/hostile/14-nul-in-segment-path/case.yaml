description: a segment path holding a NUL character is "not found" at the segment's line, escaped (ValueError from os.stat before; found by the fuzz)
args: [validate, --no-feasibility, composite.yaml]
exit: 1
rule: composite.missing-machine
line: composite.yaml:7
stdout: ["machine file 'stand\\x00.yaml' not found"]
