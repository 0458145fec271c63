kind: scenario
version: 1
name: step-down-15-heldout
description: >-
  Held out: four 15 cm step-downs at uneven spacings (x = 1.8, 3.0, 4.8 and 5.9 m), then level ground.
duration: 20
terrain:
  - {kind: step, x: 1.8, height: -0.15}
  - {kind: step, x: 3.0, height: -0.15}
  - {kind: step, x: 4.8, height: -0.15}
  - {kind: step, x: 5.9, height: -0.15}
