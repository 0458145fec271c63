description: "--address without --backend ray is a usage error given before a finished search's folder is touched (result.json and report.html stay)"
args: ["optimize", "machine.yaml", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume", "--address", "127.0.0.1:1"]
exit: 2
output_lines: 1
stderr: ["--address names a Ray cluster: it goes with --backend ray"]
exists: [o/result.json, o/report.html]
