description: "a model asking for a 100 000 x 100 000 px offscreen buffer (was 'no offscreen renderer works here ... install EGL') renders its video in fsmtool's own buffer"
args: ["simulate", "machine.yaml", "--duration", "0.1", "--no-feasibility", "--video", "--video-size", "64x48", "--out", "out"]
exit: 0
outputs: ["out"]
exists: ["out/report.mp4"]
not_stderr: ["EGL", "offscreen"]
slow: true
