kind: scenario
version: 1
name: run-pushes-450-train
description: >-
  Training for the run: torso pushes of 450 N for 0.1 s every 2.5 s from 1.7 s, backwards first.
duration: 20
pushes:
  - {at: 1.7, every: 2.5, force: -450, duration: 0.1, body: torso, alternate: true}
