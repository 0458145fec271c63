kind: scenario
version: 1
name: step-down-course-far
description: >-
  A variation of the step-down course for training: three 20 cm step-downs farther apart (x = 2.2,
  4.0 and 5.9 m), then up 6 degrees from x = 7.5 m, down 6 degrees from x = 11 m, level from x = 14 m.
duration: 20
terrain:
  - {kind: step, x: 2.2, height: -0.20}
  - {kind: step, x: 4.0, height: -0.20}
  - {kind: step, x: 5.9, height: -0.20}
  - {kind: slope, x: 7.5, degrees: 6}
  - {kind: slope, x: 11.0, degrees: -6}
  - {kind: slope, x: 14.0, degrees: 0}
