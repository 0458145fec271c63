kind: scenario
version: 1
name: push-1e308
pushes:
  - {at: 0.2, force: 1e308}
