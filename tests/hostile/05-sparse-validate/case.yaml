description: a 3 GB sparse file is refused from its size before a byte is read (48 s and 3.1 GB before)
args: [validate, --no-feasibility, big.yaml]
setup: [sparse: {name: big.yaml, size: 3000000000}]
exit: 1
rule: yaml.too-large
line: big.yaml:1
stdout: ["is 3000000000 bytes; more than 1000000 is refused"]
