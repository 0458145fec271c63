kind: scenario
version: 1
name: natural-step-up-5-heldout
description: The ground rises by 5 cm at x = 4.3 m (held out; another point of the stride than step-up-5.yaml).
duration: 20
terrain:
  - {kind: step, x: 4.3, height: 0.05}
