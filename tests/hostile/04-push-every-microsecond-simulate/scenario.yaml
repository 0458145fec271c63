kind: scenario
version: 1
name: every-microsecond
pushes:
  - at: 0.1
    force: 50
    duration: 0.000001
    every: 0.000001
