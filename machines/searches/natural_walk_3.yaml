# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Stage 3 of the natural walk (docs/authoring.md, "A natural walk"): from stage 2's best
# (natural_walk/stage3.yaml), a push-off gain for the trailing ankle ('load') and the swinging one
# searched too, toe-off and double support weighted twice as much; flat ground, 12 s runs. Its best
# (1281 evaluations) is natural_walk/stage4.yaml.
version: 1
kind: search
name: natural_walk_3
machine: natural_walk/stage3.yaml
method: cma
generations: 80
population: 16
sigma: 0.2
duration: 12
seed: 3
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
  - {path: states.load.gains.swing_ankle.kp, range: 4}
  - {path: states.swing.gains.swing_ankle.kp, range: 3}
objective:
  fall: 1000
  speed: {weight: 300, target: 1.28}
  cadence: 3
  toe_off: 10
  double_support: 10
  tracking: 8
  push_off: 6
  strike_knee: 3
  torso: 2
scenarios:
  training: [flat]
