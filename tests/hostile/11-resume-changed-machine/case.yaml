description: "a resume after the machine file changed (one kp) is refused: the old best was measured on another machine"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 2
stderr: ["machine file of 'stand' as it was then (it has changed since)"]
