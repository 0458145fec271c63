kind: scenario
version: 1
name: step-down-22-heldout
description: >-
  Held out: three 22 cm step-downs 2 m apart (x = 2.5, 4.5 and 6.5 m), then up 6 degrees from
  x = 8.5 m and down 6 degrees from x = 12.5 m.
duration: 20
terrain:
  - {kind: step, x: 2.5, height: -0.22}
  - {kind: step, x: 4.5, height: -0.22}
  - {kind: step, x: 6.5, height: -0.22}
  - {kind: slope, x: 8.5, degrees: 6}
  - {kind: slope, x: 12.5, degrees: -6}
