description: "optimize into a simulate folder is refused (its metrics are not a search's), nothing removed"
args: ["optimize", "machine.yaml", "--population", "2", "--duration", "0.2", "--generations", "1", "--out", "out"]
exit: 2
output_lines: 1
stderr: ["holds files fsmtool did not write ('metrics.json')"]
