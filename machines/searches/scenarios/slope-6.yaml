kind: scenario
version: 1
name: slope-6
description: From x = 2 m the ground climbs at 6 degrees, then from x = 10 m it falls at 6 degrees (held out).
duration: 20
terrain:
  - {kind: slope, x: 2.0, degrees: 6}
  - {kind: slope, x: 10.0, degrees: -6}
