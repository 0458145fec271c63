description: "simulate into a finished search's folder is refused naming it as a search of fsmtool optimize (not 'files fsmtool did not write'); nothing in it is touched"
args: [simulate, machine.yaml, --duration, "0.1", --no-report, --out, o]
exit: 2
output_lines: 1
stderr: ["holds a search of fsmtool optimize ('best.yaml', 'checkpoint.json', 'history.csv' ...)"]
not_stderr: ["did not write"]
