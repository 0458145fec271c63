kind: scenario
version: 1
name: pushes-700-heldout
description: Torso pushes of 700 N for 0.1 s every 4 s from 3.1 s, backwards first (held out).
duration: 20
pushes:
  - {at: 3.1, every: 4.0, force: -700, duration: 0.1, body: torso, alternate: true}
