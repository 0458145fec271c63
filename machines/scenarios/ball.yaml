# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: ball
description: A 3 kg ball at 8 m/s thrown from the front into the torso, 1.2 m above the ground.
duration: 20
balls:
  - {at: 5.0, mass: 3.0, speed: 8.0, height: 1.2, from: front}
