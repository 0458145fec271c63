description: "a 3 MB checkpoint (sparse) for a search whose largest checkpoint is about 2 MB is refused from its size, unread (3 million cma.costs entries took 37 s)"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
setup:
  - sparse: {name: o/checkpoint.json, size: 3000000}
exit: 1
output_lines: 1
stderr: ["more than this search writes"]
