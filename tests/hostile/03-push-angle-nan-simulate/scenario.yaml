kind: scenario
version: 1
name: push-angle-nan
pushes:
  - {at: 0.2, force: 100, angle: .nan}
