# yaml-language-server: $schema=../schemas/composite.schema.json
#
# The course project's fourth machine: no states of its own, it hands control to the stand, the walk
# and the run at the right times and reshapes them as it goes (see docs/composite.md).
version: 1
kind: composite
name: walk_run
description: >-
  Stand for 3 s, then walk faster and faster (every timed state shrinking from 0.3 to 0.2 s) for
  10 s, then run (states shrinking from 0.28 to 0.18 s) until 23 s. The walk hands over to the run
  only at the end of a walk cycle, where successive poses are close.
schedule:
  - machine: stand.yaml
    until: 3.0          # [s] a held pose: the walk takes over at once at 3 s
  - machine: walk.yaml
    until: 13.0         # [s] due at 13 s, switches at the end of the cycle that is running then
    switch: cycle_end
    durations: {from: 0.3, to: 0.2}    # [s] the lift state: shorter states, faster walk
  - machine: run.yaml
    until: 23.0         # [s] the end of the run
    durations: {from: 0.28, to: 0.18}  # [s] both run states
