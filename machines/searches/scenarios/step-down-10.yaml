kind: scenario
version: 1
name: step-down-10
description: The ground drops by 10 cm at x = 3 m (training).
duration: 20
terrain:
  - {kind: step, x: 3.0, height: -0.10}
