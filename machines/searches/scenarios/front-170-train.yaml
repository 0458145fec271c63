# yaml-language-server: $schema=../../../schemas/scenario.schema.json
kind: scenario
version: 1
name: front-170-train
description: >-
  Training for walk3d: torso pushes of 170 N for 0.2 s every 3 s from 2 s, alternating forwards and
  backwards, a quarter turn off the axes every other time (so the search sees diagonal pushes too).
duration: 30
pushes:
  - {at: 2.0, every: 6.0, force: 170, duration: 0.2, body: torso, direction: forward, alternate: true}
  - {at: 5.0, every: 6.0, force: 170, duration: 0.2, body: torso, angle: 45, alternate: true}
