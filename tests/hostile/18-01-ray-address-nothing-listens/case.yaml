description: "--backend ray --address HOST:PORT where nothing listens (Ray retries such an address for ever) is refused within 5 s in one line, before a finished search folder is touched"
args: ["optimize", "machine.yaml", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume", "--backend", "ray", "--address", "127.0.0.1:1"]
exit: 1
output_lines: 1
stderr: ["cannot reach Ray at 127.0.0.1:1: nothing answers there within 5 s"]
exists: [o/result.json, o/report.html]
timeout: 30
