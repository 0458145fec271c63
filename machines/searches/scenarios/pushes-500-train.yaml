kind: scenario
version: 1
name: pushes-500-train
description: Torso pushes of 500 N for 0.1 s every 3 s from 1.5 s, alternating forwards and backwards (training).
duration: 20
pushes:
  - {at: 1.5, every: 3.0, force: 500, duration: 0.1, body: torso, alternate: true}
