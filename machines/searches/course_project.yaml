# yaml-language-server: $schema=../../schemas/search.schema.json
#
# The course project's part 3 as it was: random local search from the best known configuration (the
# walk's own gains), each candidate kept only if it does better, the measure the sum of the joint
# angular velocities and nothing else. Run it to see what that measure rewards (docs/optimize.md,
# "The course project's method"): the sum shrinks when the biped moves less, and a biped that falls
# early stops moving sooner, so the winners stand still or fall.
version: 1
kind: search
name: course_project
description: >-
  The course project's random local search on the walk's PD gains, measured by the sum of |joint
  angular velocity| alone, on flat ground.
machine: ../walk.yaml
method: local          # the course project's method
generations: 8
population: 8
sigma: 0.3             # log-gain units: about +-35 % per step
duration: 10           # [s]
seed: 0
parameters:
  - path: gains.*.*    # every kp and kd of the default table
    range: 4           # within [k / 4, 4 k]
objective:
  seed: 1              # the course project's measure, unchanged: sum |joint angular velocity| [rad]
scenarios:
  training: [flat]
