# yaml-language-server: $schema=../../schemas/search.schema.json
#
# How machines/natural_walk3d.yaml was found (docs/authoring.md, "A 3D walk that looks human"): CMA-ES over
# every sagittal key-pose angle and the swing thigh's roll of the four states, the timed states' durations,
# both planes' balance feedback and the sagittal gains, scored on the reference curves, pinzone2014 (tracking: the
# Gait Profile Score of thigh, knee and ankle) and the gait events' human bands, trained on flat ground and
# on side pushes a little stronger than the ones it must hold.
version: 1
kind: search
name: natural_walk3d
description: >-
  A 3D walk that looks human: the mean cycle after 2 s against the pinzone2014 curves and gait events (cadence,
  toe-off, double support, push-off, the knee at heel strike), at 1.3 m/s, on its line and heading, under
  170 N side pushes in training; held out: issue 14's +-150 N x 0.2 s side pushes every 3 s.
machine: ../natural_walk3d.yaml
method: cma
generations: 20
population: 14
sigma: 0.12
duration: 8  # [s] of each run: 6 s of steady cycles after the 2 s every walking term leaves out
seed: 4
holdout_every: 5
parameters:
  - {path: states.loading.targets.torso, spread: 0.1}  # [rad]
  - {path: states.loading.targets.swing_hip, spread: 0.4}  # [rad]
  - {path: states.loading.targets.swing_knee, spread: 0.5}  # [rad]
  - {path: states.loading.targets.swing_ankle, spread: 0.4}  # [rad]
  - {path: states.loading.targets.stance_knee, spread: 0.3}  # [rad]
  - {path: states.loading.targets.stance_ankle, spread: 0.35}  # [rad]
  - {path: states.loading.targets.swing_hip_roll, spread: 0.1}  # [rad]
  - {path: states.swing.targets.torso, spread: 0.1}  # [rad]
  - {path: states.swing.targets.swing_hip, spread: 0.4}  # [rad]
  - {path: states.swing.targets.swing_knee, spread: 0.5}  # [rad]
  - {path: states.swing.targets.swing_ankle, spread: 0.4}  # [rad]
  - {path: states.swing.targets.stance_knee, spread: 0.3}  # [rad]
  - {path: states.swing.targets.stance_ankle, spread: 0.35}  # [rad]
  - {path: states.swing.targets.swing_hip_roll, spread: 0.1}  # [rad]
  - {path: states.extend.targets.torso, spread: 0.1}  # [rad]
  - {path: states.extend.targets.swing_hip, spread: 0.4}  # [rad]
  - {path: states.extend.targets.swing_knee, spread: 0.5}  # [rad]
  - {path: states.extend.targets.swing_ankle, spread: 0.4}  # [rad]
  - {path: states.extend.targets.stance_knee, spread: 0.3}  # [rad]
  - {path: states.extend.targets.stance_ankle, spread: 0.35}  # [rad]
  - {path: states.extend.targets.swing_hip_roll, spread: 0.1}  # [rad]
  - {path: states.reach.targets.torso, spread: 0.1}  # [rad]
  - {path: states.reach.targets.swing_hip, spread: 0.4}  # [rad]
  - {path: states.reach.targets.swing_knee, spread: 0.5}  # [rad]
  - {path: states.reach.targets.swing_ankle, spread: 0.4}  # [rad]
  - {path: states.reach.targets.stance_knee, spread: 0.3}  # [rad]
  - {path: states.reach.targets.stance_ankle, spread: 0.35}  # [rad]
  - {path: states.reach.targets.swing_hip_roll, spread: 0.1}  # [rad]
  - {path: states.loading.duration, spread: 0.1}  # [s] the rhythm
  - {path: states.swing.duration, spread: 0.08}
  - {path: states.extend.duration, low: 0.01, high: 0.2}
  - {path: states.loading.balance.cv, spread: 0.3}  # [rad s/m] speed feedback
  - {path: states.extend.balance.cv, spread: 0.3}
  - {path: states.reach.balance.cd, spread: 1.0}  # [rad/m] foot placement
  - {path: states.reach.balance.cv, spread: 0.3}
  - {path: states.swing.balance.cv_lateral, spread: 0.3}  # [rad s/m] and sideways
  - {path: states.reach.balance.cd_lateral, spread: 0.4}  # [rad/m]
  - {path: gains.torso.kp, range: 2}  # [N m/rad] within a factor of 2
  - {path: gains.hip.kp, range: 2}
  - {path: gains.knee.kp, range: 2}
  - {path: gains.ankle.kp, range: 2}
  - {path: states.reach.gains.swing_knee.kp, range: 3}  # the swing knee's own stiffness late in swing
  - {path: states.extend.gains.swing_knee.kp, range: 3}
  - {path: states.reach.targets.torso_roll, spread: 0.1}  # [rad] a lean toward the stance leg
  - {path: states.loading.targets.torso_roll, spread: 0.1}
objective:
  fall: 1000
  speed: {weight: 100, target: 1.3}  # [m/s]
  tracking: 4  # per degree of Gait Profile Score (thigh, knee, ankle against the reference's mean)
  cadence: 3  # per step/min outside 100-125
  toe_off: 4  # per % outside 57-64
  double_support: 4  # per % outside 14-26
  push_off: 4  # per degree of plantarflexion short of -10 between 55 and 70 % of the cycle
  strike_knee: 4  # per degree of knee flexion above 10 at heel strike
  lateral: 10  # per metre of sideways travel
  heading: 1  # per degree of heading drift
scenarios:
  training: [flat, scenarios/side-170-train.yaml]
  heldout: [../scenarios/side_pushes.yaml]
