description: a 3 GB sparse file as a segment is refused at the segment's line from its size (48 s and 3.1 GB before)
args: [validate, --no-feasibility, composite.yaml]
setup: [sparse: {name: big.yaml, size: 3000000000}]
exit: 1
rule: composite.unreadable-machine
line: composite.yaml:7
stdout: ["machine file 'big.yaml' is 3000000000 bytes"]
