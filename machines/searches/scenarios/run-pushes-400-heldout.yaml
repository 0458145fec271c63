kind: scenario
version: 1
name: run-pushes-400-heldout
description: >-
  Held out for the run: torso pushes of 400 N for 0.1 s every 3.1 s from 3.4 s, backwards first.
duration: 20
pushes:
  - {at: 3.4, every: 3.1, force: -400, duration: 0.1, body: torso, alternate: true}
