# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Issue 24's course walk, stage 3: stage 2 (walk_courses_2.yaml, from stage 1's best) fitted its draws
# (13 of 13 training runs up, 3 of 8 held-out courses fallen, and 39 of 50 of `fsmtool stress --seed 1`
# crossed against stage 1's 41): a generation's best is the luckiest of noisy scores. This stage starts
# again from stage 1's best with 16 courses a generation (less noise per score) and a smaller step.
version: 1
kind: search
name: walk_courses_3
machine: walk_courses/stage1.yaml
method: cma
generations: 8
population: 12
sigma: 0.15
duration: 20
seed: 3
holdout_every: 4
parameters:
  - {path: states.*.targets.*, spread: 0.15}   # [rad] every key-pose angle of both states
  - {path: states.lift.duration, spread: 0.06}  # [s] the rhythm
  - {path: states.*.balance.*, spread: 0.5}     # [rad/m], [rad s/m] SIMBICON's cd and cv
  - {path: gains.*.*, range: 2}                 # every default kp and kd within a factor of 2
objective:
  fall: 2000
  speed: {weight: 400, target: 0.7}  # [m/s] a floor
  effort: 1
scenarios:
  training:
    - flat
    - {draw: courses, count: 16, drop: 0.2, step: 0.1, slope: 8, spacing: [1, 3]}
  heldout:
    - {draw: courses, count: 8}
