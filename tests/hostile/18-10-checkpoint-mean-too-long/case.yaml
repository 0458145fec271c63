description: "a CMA-ES mean of 100 values for a search of 8 parameters is refused from its length, before the schema walks it (a million-element mean took 14 s)"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
output_lines: 1
stderr: ["'state.cma.mean' holds 100 entries; this search writes at most 8"]
