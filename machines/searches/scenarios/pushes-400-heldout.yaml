kind: scenario
version: 1
name: pushes-400-heldout
description: Torso pushes of 400 N for 0.1 s every 2.7 s from 2.6 s, alternating (held out).
duration: 20
pushes:
  - {at: 2.6, every: 2.7, force: 400, duration: 0.1, body: torso, alternate: true}
