kind: scenario
version: 1
name: step-down-course-c
description: >-
  A variation of the step-down course for training: three 20 cm step-downs at x = 1.8, 3.6 and 4.9 m (1.8 and 1.3 m apart), then down 6 degrees from x = 6.5 m, up 6 degrees from x = 10 m, level from x = 13 m.
duration: 20
terrain:
  - {kind: step, x: 1.8, height: -0.20}
  - {kind: step, x: 3.6, height: -0.20}
  - {kind: step, x: 4.9, height: -0.20}
  - {kind: slope, x: 6.5, degrees: -6}
  - {kind: slope, x: 10.0, degrees: 6}
  - {kind: slope, x: 13.0, degrees: 0}
