kind: scenario
version: 1
name: pushes-300-heldout
description: Torso pushes of 300 N for 0.1 s every 2.5 s from 3.3 s, backwards first (held out, never trained on).
duration: 20
pushes:
  - {at: 3.3, every: 2.5, force: -300, duration: 0.1, body: torso, alternate: true}
