kind: scenario
version: 1
name: every-tiny
pushes:
  - {at: 0.1, force: 50, duration: 1e-300, every: 1e-300}
