description: "a CMA-ES state that does not fit the search (one cost for a population of 2) is one clear error before the folder is touched"
args: ["optimize", "machine.yaml", "--method", "cma", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 1
stderr: ["'cma.costs[0]' has 1 costs, the population is 2"]
