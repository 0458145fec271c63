# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Issue 24's course walk, stage 1: from the rough-terrain walk (machines/walk_rough.yaml), over every
# key-pose angle, the lift duration, both states' balance feedback (cd, cv) and the default gains,
# trained on 8 random courses drawn afresh each generation (drops up to 0.2 m, steps up to 0.1 m,
# slopes up to +-8 deg, a change every 1-3 m: the figures `fsmtool stress` measures) and flat ground.
# The fall term dominates; the speed floor is low (0.7 m/s): a slower, more careful walk is allowed,
# not a shuffle. Judged on 8 held-out courses no generation draws.
version: 1
kind: search
name: walk_courses
machine: ../walk_rough.yaml
method: cma
generations: 10
population: 12
sigma: 0.3
duration: 14
seed: 0
holdout_every: 5
parameters:
  - {path: states.*.targets.*, spread: 0.15}   # [rad] every key-pose angle of both states
  - {path: states.lift.duration, spread: 0.06}  # [s] the rhythm
  - {path: states.*.balance.*, spread: 0.5}     # [rad/m], [rad s/m] SIMBICON's cd and cv
  - {path: gains.*.*, range: 2}                 # every default kp and kd within a factor of 2
objective:
  fall: 2000
  speed: {weight: 400, target: 0.7}  # [m/s] a floor: slower than the start is allowed
  effort: 1
scenarios:
  training:
    - flat
    - {draw: courses, count: 8, drop: 0.2, step: 0.1, slope: 8, spacing: [1, 3]}
  heldout:
    - {draw: courses, count: 8}
