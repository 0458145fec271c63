description: "state.generation = 2.0 (JSON Schema counts it an integer) is refused as not an integer, before the folder is touched"
args: ["optimize", "machine.yaml", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
output_lines: 1
stderr: ["'state.generation' must be an integer, got 2.0"]
exists: [o/result.json, o/report.html]
