description: a segment file one byte over the size limit gets a finding at the segment's line
args: [validate, --no-feasibility, composite.yaml]
setup: [sparse: {name: big.yaml, size: 1000001}]
exit: 1
rule: composite.unreadable-machine
line: composite.yaml:7
stdout: ["machine file 'big.yaml' is 1000001 bytes; more than 1000000 is refused"]
