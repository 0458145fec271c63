description: "--out naming a folder with files fsmtool did not write is refused, and nothing in it is touched"
args: ["simulate", "machine.yaml", "--duration", "0.2", "--out", "out"]
exit: 2
output_lines: 1
stderr: ["holds files fsmtool did not write ('thesis.tex')"]
