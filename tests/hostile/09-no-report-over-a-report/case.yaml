description: "a --no-report stand run into a walk's video run leaves only its own metrics: no old report, video, plot or temporary"
args: ["simulate", "machine.yaml", "--duration", "0.2", "--no-report", "--out", "out"]
exit: 0
outputs: ["out"]
exists: ["out/metrics.json", "out/fsmtool-run.json"]
absent: ["out/report.html", "out/report.mp4", "out/report.gif", "out/joints.png", "out/.metrics.tmp.json"]
stdout: ["stand: 0.2 s simulated"]
