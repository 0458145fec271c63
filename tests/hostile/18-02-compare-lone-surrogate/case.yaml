description: "a lone surrogate in metrics.json's machine is refused as no plain name, quoted escaped (nothing to encode fails)"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["'machine' must be a plain name", "got 'walk\\ud800'"]
output_lines: 1
absent: [out]
