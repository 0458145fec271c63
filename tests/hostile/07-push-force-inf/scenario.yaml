kind: scenario
version: 1
name: force-inf
pushes:
  - {at: 0.5, force: .inf}
  - {at: 1.0, force: .nan}
  - {at: 1.5, force: -1e308}
