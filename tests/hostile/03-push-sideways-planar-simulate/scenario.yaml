kind: scenario
version: 1
name: push-sideways
pushes:
  - {at: 0.2, force: 100, direction: left}
  - {at: 0.3, force: 100, angle: 1e-9}
