kind: scenario
version: 1
name: step-down-course-b
description: >-
  A variation of the step-down course for training: three 20 cm step-downs at x = 2.4, 3.7 and 5.4 m (1.3 and 1.7 m apart), then up 6 degrees from x = 7 m, down 6 degrees from x = 11 m, level from x = 15 m.
duration: 20
terrain:
  - {kind: step, x: 2.4, height: -0.20}
  - {kind: step, x: 3.7, height: -0.20}
  - {kind: step, x: 5.4, height: -0.20}
  - {kind: slope, x: 7.0, degrees: 6}
  - {kind: slope, x: 11.0, degrees: -6}
  - {kind: slope, x: 15.0, degrees: 0}
