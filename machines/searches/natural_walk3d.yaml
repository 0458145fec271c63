# yaml-language-server: $schema=../../schemas/search.schema.json
#
# The last stage of the search that found machines/natural_walk3d.yaml (docs/authoring.md, "A 3D walk that
# looks human"): CMA-ES over the four states' sagittal targets, the swing thigh's and the trunk's roll, the
# timed durations, both planes' balance feedback and the gains (53 numbers), on 20 s runs on flat ground,
# scored on the reference curves, pinzone2014 (tracking: the Gait Profile Score of thigh, knee and ankle) and the
# gait events' human bands, with issue 14's side pushes held out. Run from the shipped machine it goes on
# from where the search stopped.
version: 1
kind: search
name: natural_walk3d
description: >-
  A 3D walk that looks human: the mean cycle after 2 s against the pinzone2014 curves and gait events (cadence,
  toe-off, double support, push-off, the knee at heel strike), at 1.2-1.4 m/s, on its line and heading;
  held out: issue 14's +-150 N x 0.2 s side pushes every 3 s.
machine: ../natural_walk3d.yaml
method: cma
generations: 40
population: 14
sigma: 0.08
duration: 20  # [s] of each run: 18 s of steady cycles after the 2 s every walking term leaves out
seed: 9
holdout_every: 5
parameters:
  - {path: states.loading.targets.torso, spread: 0.1}
  - {path: states.loading.targets.swing_hip, spread: 0.4}
  - {path: states.loading.targets.swing_knee, spread: 0.5}
  - {path: states.loading.targets.swing_ankle, spread: 0.4}
  - {path: states.loading.targets.stance_knee, spread: 0.3}
  - {path: states.loading.targets.stance_ankle, spread: 0.35}
  - {path: states.loading.targets.swing_hip_roll, spread: 0.1}
  - {path: states.swing.targets.torso, spread: 0.1}
  - {path: states.swing.targets.swing_hip, spread: 0.4}
  - {path: states.swing.targets.swing_knee, spread: 0.5}
  - {path: states.swing.targets.swing_ankle, spread: 0.4}
  - {path: states.swing.targets.stance_knee, spread: 0.3}
  - {path: states.swing.targets.stance_ankle, spread: 0.35}
  - {path: states.swing.targets.swing_hip_roll, spread: 0.1}
  - {path: states.extend.targets.torso, spread: 0.1}
  - {path: states.extend.targets.swing_hip, spread: 0.4}
  - {path: states.extend.targets.swing_knee, spread: 0.5}
  - {path: states.extend.targets.swing_ankle, spread: 0.4}
  - {path: states.extend.targets.stance_knee, spread: 0.3}
  - {path: states.extend.targets.stance_ankle, spread: 0.35}
  - {path: states.extend.targets.swing_hip_roll, spread: 0.1}
  - {path: states.reach.targets.torso, spread: 0.1}
  - {path: states.reach.targets.swing_hip, spread: 0.4}
  - {path: states.reach.targets.swing_knee, spread: 0.5}
  - {path: states.reach.targets.swing_ankle, spread: 0.4}
  - {path: states.reach.targets.stance_knee, spread: 0.3}
  - {path: states.reach.targets.stance_ankle, spread: 0.35}
  - {path: states.reach.targets.swing_hip_roll, spread: 0.1}
  - {path: states.loading.duration, spread: 0.1}
  - {path: states.swing.duration, spread: 0.08}
  - {path: states.extend.duration, low: 0.01, high: 0.2}
  - {path: states.loading.balance.cv, spread: 0.3}
  - {path: states.extend.balance.cv, spread: 0.3}
  - {path: states.reach.balance.cd, spread: 1.0}
  - {path: states.reach.balance.cv, spread: 0.3}
  - {path: states.swing.balance.cv_lateral, spread: 0.3}
  - {path: states.reach.balance.cd_lateral, spread: 0.4}
  - {path: gains.torso.kp, range: 2}
  - {path: gains.hip.kp, range: 2}
  - {path: gains.knee.kp, range: 2}
  - {path: gains.ankle.kp, range: 2}
  - {path: states.reach.gains.swing_knee.kp, range: 3}
  - {path: states.extend.gains.swing_knee.kp, range: 3}
  - {path: states.reach.targets.torso_roll, spread: 0.1}
  - {path: states.loading.targets.torso_roll, spread: 0.1}
  - {path: gains.heading.kp, range: 2}
  - {path: gains.heading.kd, range: 2}
  - {path: gains.hip_yaw.kp, range: 2}
  - {path: gains.torso_roll.kp, range: 2}
  - {path: gains.hip_roll.kp, range: 2}
  - {path: gains.ankle_roll.kp, range: 2}
  - {path: states.reach.balance.cv_lateral, spread: 0.3}
  - {path: states.loading.balance.cv_lateral, spread: 0.3}
objective:
  fall: 1000
  speed: {weight: 100, target: 1.3}  # [m/s]
  tracking: 4  # per degree of Gait Profile Score (thigh, knee, ankle against the reference's mean)
  cadence: 2  # per step/min outside 100-125
  toe_off: 4  # per % outside 57-64
  double_support: 4  # per % outside 14-26
  push_off: 3  # per degree of plantarflexion short of -10 between 55 and 70 % of the cycle
  strike_knee: 3  # per degree of knee flexion above 10 at heel strike
  lateral: 20  # per metre of sideways travel
  heading: 3  # per degree of heading drift
scenarios:
  training: [flat]
  heldout: [../scenarios/side_pushes.yaml, scenarios/natural_walk3d-side-170-late.yaml]
