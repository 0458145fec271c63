description: "a CMA-ES mean edited by hand no longer replays from the told costs, and is refused before the folder is touched (the replay needs cma, whose import of scipy and matplotlib takes seconds)"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
stderr: ["'cma' does not replay to its saved mean and step size"]
timeout: 15
