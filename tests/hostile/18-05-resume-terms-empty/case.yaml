description: "a finished search's checkpoint with records[0].terms = {} (it passes the schema) is refused before the folder is touched: result.json and report.html stay, the manifest stays complete"
args: ["optimize", "machine.yaml", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
output_lines: 1
stderr: ["'records[0]' has the terms []"]
exists: [o/result.json, o/report.html]
