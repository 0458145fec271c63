description: "a thigh of mass=\"inf\" (diverged, then the summary raised TypeError after the folder was committed) is refused before the run; the finished run folder it names stays untouched"
args: ["simulate", "machine.yaml", "--duration", "0.5", "--no-report", "--out", "out"]
exit: 1
stderr: ["body_mass of body 'thigh_l' is inf"]
output_lines: 2
