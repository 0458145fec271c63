# yaml-language-server: $schema=../../../schemas/scenario.schema.json
kind: scenario
version: 1
name: step-down-course
description: >-
  Issue 12's rough course, the kind of terrain SIMBICON's demo walks on: three successive 20 cm
  step-downs at x = 2, 3.5 and 5 m, then a 6 degree climb from x = 7 m and a 6 degree descent from
  x = 11 m, level again from x = 15 m (the target).
duration: 20
terrain:
  - {kind: step, x: 2.0, height: -0.20}
  - {kind: step, x: 3.5, height: -0.20}
  - {kind: step, x: 5.0, height: -0.20}
  - {kind: slope, x: 7.0, degrees: 6}
  - {kind: slope, x: 11.0, degrees: -6}
  - {kind: slope, x: 15.0, degrees: 0}
