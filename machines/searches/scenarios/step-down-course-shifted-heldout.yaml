kind: scenario
version: 1
name: step-down-course-shifted-heldout
description: >-
  Held out: the step-down course 0.6 m further on: three 20 cm step-downs at x = 2.6, 4.1 and 5.6 m, then up 6 degrees from x = 7.6 m, down 6 degrees from x = 11.6 m, level from x = 15.6 m.
duration: 20
terrain:
  - {kind: step, x: 2.6, height: -0.20}
  - {kind: step, x: 4.1, height: -0.20}
  - {kind: step, x: 5.6, height: -0.20}
  - {kind: slope, x: 7.6, degrees: 6}
  - {kind: slope, x: 11.6, degrees: -6}
  - {kind: slope, x: 15.6, degrees: 0}
