description: "a resume by local search of a CMA-ES checkpoint is refused naming the method"
args: ["optimize", "machine.yaml", "--method", "local", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 2
stderr: ["--method cma (this run: local)"]
