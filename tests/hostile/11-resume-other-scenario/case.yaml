description: "a resume in a scenario the search did not run in is refused naming the scenario"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume", "--scenario", "scenario.yaml"]
exit: 2
stderr: ["--scenario not given (this run: "]
