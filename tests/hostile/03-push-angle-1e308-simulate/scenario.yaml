kind: scenario
version: 1
name: push-angle-1e308
pushes:
  - {at: 0.2, force: 100, angle: 1e308}
