description: "every cost of a finished search's checkpoint set to 1e308 (within the schema) is refused, a cost is bounded by the terms and weights; nothing in the folder is touched"
args: ["optimize", "machine.yaml", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
output_lines: 1
stderr: ["costs 1e+308; a cost is at most"]
exists: [o/result.json, o/report.html]
