description: "a checkpoint of the earlier format (kind: checkpoint, no record of each evaluation) is refused in one line saying what to do, the folder untouched"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 2
output_lines: 1
stderr: ["is of an earlier fsmtool (kind 'checkpoint'), which kept no record of each evaluation: it cannot be resumed"]
