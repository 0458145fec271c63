# yaml-language-server: $schema=../../schemas/search.schema.json
#
# The last stage of machines/natural_walk.yaml (docs/authoring.md, "A natural walk"): the human-shaped walk
# of natural_walk_3.yaml (natural_walk/stage4.yaml) made to hold issue 20's perturbations, with the shape
# terms kept: every candidate walks on flat ground, under +-300 N x 0.1 s pushes every 4 s, over a 5 cm
# step up and a 5 cm step down; held out, the pushes at other phases (backwards first) and the steps at
# another point of the stride.
# Run (2 shared cores, about 40 min): 481 evaluations; training cost 947.6 -> 79.6, the best (evaluation
# 308) holding every held-out run too. Over 30 s on flat ground the best walks 1.46 m/s with toe-off and
# double support just outside their bands, so machines/natural_walk.yaml is evaluation 371 (cost 83.6),
# the top candidate that held the most must-hold figures (docs/authoring.md, "A natural walk").
version: 1
kind: search
name: natural_walk
machine: natural_walk/stage4.yaml
method: cma
generations: 30
population: 16
sigma: 0.12
duration: 24
seed: 4
holdout_every: 5
parameters:
  - {path: states.*.targets.torso, spread: 0.2}
  - {path: states.*.targets.swing_hip, spread: 0.3}
  - {path: states.*.targets.swing_knee, low: -1.7, high: 0.0}
  - {path: states.*.targets.swing_ankle, spread: 0.3}
  - {path: states.*.targets.stance_knee, low: -0.8, high: 0.0}
  - {path: states.*.targets.stance_ankle, spread: 0.3}
  - {path: states.load.duration, low: 0.08, high: 0.2}
  - {path: states.swing.duration, low: 0.15, high: 0.35}
  - {path: states.reach.duration, low: 0.1, high: 0.45}
  - {path: states.swing.balance.*, spread: 0.8}
  - {path: states.reach.balance.*, spread: 0.8}
  - {path: gains.*.kp, range: 2}
  - {path: states.load.gains.swing_ankle.kp, range: 3}
  - {path: states.swing.gains.swing_ankle.kp, range: 3}
objective:
  fall: 20000  # a fall late in a run still costs about as much as the shape terms
  speed: {weight: 300, target: 1.28}
  cadence: 3
  toe_off: 10
  double_support: 10
  tracking: 10
  push_off: 8
  strike_knee: 3
  torso: 2
scenarios:
  training: [flat, ../scenarios/pushes-300.yaml, ../scenarios/step-up-5.yaml, ../scenarios/step-down-5.yaml]
  heldout: [scenarios/natural-pushes-300-heldout.yaml, scenarios/natural-step-up-5-heldout.yaml,
            scenarios/natural-step-down-5-heldout.yaml]
