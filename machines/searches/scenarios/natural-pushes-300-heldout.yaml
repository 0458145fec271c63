kind: scenario
version: 1
name: natural-pushes-300-heldout
description: Torso pushes of 300 N for 0.1 s every 4 s from 3.3 s, backwards first, alternating (held out; other push phases than pushes-300.yaml).
duration: 20
pushes:
  - {at: 3.3, every: 4.0, force: -300, duration: 0.1, body: torso, alternate: true}
