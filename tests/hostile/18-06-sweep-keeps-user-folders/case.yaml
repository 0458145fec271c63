description: "hidden folders beside the output named like fsmtool's temporaries but not marked as its own (a PID above pid_max, a user's subfolders, no marker) are left whole; the run itself succeeds"
args: ["simulate", "machine.yaml", "--duration", "0.2", "--no-report", "--out", "run1"]
exit: 0
outputs: ["run1"]
exists: ["run1/metrics.json", ".run1.fsmtool-4000000-precious/chapter1/draft.tex", ".run1.fsmtool-4000000-precious/metrics.json",
         ".run1.fsmtool-old-4000000-0123abcd/run/notes/a.txt", ".run1.fsmtool-4000000-89abcdef/metrics.json"]
absent: ["run1/.fsmtool-staging"]
stdout: ["stand: 0.2 s simulated"]
