description: "what a killed run left beside the folder (hidden siblings with fsmtool's marker and only its files, of a dead PID) is still removed by the next run"
args: ["simulate", "machine.yaml", "--duration", "0.2", "--no-report", "--out", "run1"]
exit: 0
outputs: ["run1", ".run1.fsmtool-4000000-0123abcd", ".run1.fsmtool-old-4000000-89abcdef"]
exists: ["run1/metrics.json"]
absent: [".run1.fsmtool-4000000-0123abcd", ".run1.fsmtool-old-4000000-89abcdef"]
stdout: ["stand: 0.2 s simulated"]
