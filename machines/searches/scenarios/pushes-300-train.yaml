kind: scenario
version: 1
name: pushes-300-train
description: Torso pushes of 300 N for 0.1 s every 3 s from 2 s, alternating forwards and backwards (training).
duration: 20
pushes:
  - {at: 2.0, every: 3.0, force: 300, duration: 0.1, body: torso, alternate: true}
