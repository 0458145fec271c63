kind: scenario
version: 1
name: step-down-course-near
description: >-
  A variation of the step-down course for training: three 20 cm step-downs closer together (x = 1.5,
  2.7 and 4.0 m), then the slopes the other way round: down 6 degrees from x = 6 m, up 6 degrees from
  x = 9 m, level from x = 12 m.
duration: 20
terrain:
  - {kind: step, x: 1.5, height: -0.20}
  - {kind: step, x: 2.7, height: -0.20}
  - {kind: step, x: 4.0, height: -0.20}
  - {kind: slope, x: 6.0, degrees: -6}
  - {kind: slope, x: 9.0, degrees: 6}
  - {kind: slope, x: 12.0, degrees: 0}
