kind: scenario
version: 1
name: step-down-18-heldout
description: >-
  Held out: three 18 cm step-downs at x = 2.1, 3.2 and 4.9 m (1.1 and 1.7 m apart), then down 6 degrees from x = 7 m, level from x = 10 m.
duration: 20
terrain:
  - {kind: step, x: 2.1, height: -0.18}
  - {kind: step, x: 3.2, height: -0.18}
  - {kind: step, x: 4.9, height: -0.18}
  - {kind: slope, x: 7.0, degrees: -6}
  - {kind: slope, x: 10.0, degrees: 0}
