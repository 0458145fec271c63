# yaml-language-server: $schema=../../../schemas/scenario.schema.json
kind: scenario
version: 1
name: run-pushes-400
description: >-
  Issue 12's target for the run: torso pushes of 400 N for 0.1 s every 2 s from 2 s, alternating
  forwards and backwards (the shipped run holds +-200 N).
duration: 20
pushes:
  - {at: 2.0, every: 2.0, force: 400, duration: 0.1, body: torso, alternate: true}
