# yaml-language-server: $schema=../../schemas/scenario.schema.json
#
# Start from a slightly different pose every seed: a cheap check that a gait does not depend on the
# exact rest pose. Try `fsmtool simulate machines/walk.yaml --scenario ... --seed 1`, 2, 3 ...
version: 1
kind: scenario
name: jostled-start
description: Random offsets of 0.01 rad (standard deviation) on the torso and every leg joint at the start.
duration: 10
start_noise: 0.01    # [rad]
