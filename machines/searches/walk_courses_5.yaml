# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Issue 24's course walk, stage 5: from stage 4's best (machines/walk_courses.yaml), the same search, 4
# generations, seed 5. Measured (49 evaluations): its best crosses 178 of 200 courses of `fsmtool stress
# --seed 1` (89.0 %, 83.9-92.6 %) against stage 4's 184: not used.
version: 1
kind: search
name: walk_courses_5
machine: ../walk_courses.yaml
method: cma
generations: 4
population: 12
sigma: 0.1
duration: 20
seed: 5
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
