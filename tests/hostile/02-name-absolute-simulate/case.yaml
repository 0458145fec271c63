description: simulate with no --out refuses a machine named "/tmp/x/victim" before running; nothing is written
args: [simulate, machine.yaml, --duration, "0.1", --no-report]
exit: 1
rule: schema.pattern
line: machine.yaml:2
absent: [runs]
