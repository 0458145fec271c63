# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Issue 24's course walk, stage 2: from stage 1's best (walk_courses/stage1.yaml: 41 of 50 held-out
# courses of seed 1 crossed, 0.89 m/s), the same parameters with a smaller step, 20 s runs (the length
# `fsmtool stress` judges a course by) and 12 courses drawn afresh each generation, seed 2.
# Measured (121 evaluations, 2 shared cores, 15 minutes): its best stayed up in all 13 training runs
# of its generation but fell on 3 of the 8 held-out courses (stage 1's best: 2) and crossed 39 of the
# first 50 courses of `fsmtool stress --seed 1` (stage 1's best: 41), at 1.06 m/s: no better, not used
# (walk_courses_3.yaml starts again from stage 1's best).
version: 1
kind: search
name: walk_courses_2
machine: walk_courses/stage1.yaml
method: cma
generations: 10
population: 12
sigma: 0.2
duration: 20
seed: 2
holdout_every: 5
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
    - {draw: courses, count: 12, drop: 0.2, step: 0.1, slope: 8, spacing: [1, 3]}
  heldout:
    - {draw: courses, count: 8}
