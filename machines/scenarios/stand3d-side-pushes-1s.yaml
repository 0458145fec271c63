# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: stand3d-side-pushes-1s
description: >-
  Issue 24's 3D stand test: torso pushes of 100 N for 0.1 s every second from 1 s, alternating towards
  the left and the right, for 20 s. A planar model refuses this file (it cannot move sideways).
duration: 20
pushes:
  - {at: 1.0, every: 1.0, force: 100, duration: 0.1, body: torso, direction: left, alternate: true}
