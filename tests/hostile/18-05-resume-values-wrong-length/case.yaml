description: "a record with one value where the search has eight parameters is refused, never written as a misaligned history row; nothing touched"
args: ["optimize", "machine.yaml", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
output_lines: 1
stderr: ["'records[1]' has 1 values; the search has 8 parameters"]
exists: [o/result.json, o/report.html]
