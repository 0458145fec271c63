kind: scenario
version: 1
name: step-down-5
description: The ground drops by 5 cm at x = 4 m (held out).
duration: 20
terrain:
  - {kind: step, x: 4.0, height: -0.05}
