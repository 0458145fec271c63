# yaml-language-server: $schema=../../schemas/machine.schema.json
#
# A SIMBICON walk on dm_control's planar walker (dm_control/suite/walker.xml, read from the installed
# package: install fsmtool[models]), bound like stand.yaml. The structure is machines/walk.yaml's: two
# states, played mirrored. The numbers come from a CMA-ES search (throwaway script over the 11 targets,
# the lift duration, cv, cd and one kp per joint kind with kd = kp / 10), started at the published
# SIMBICON table with the hip targets moved into this model's hip range and the paper's gains scaled to a
# walker a third of biped2d's mass; every candidate was run from rest on flat ground, from a jostled
# start (0.03 rad) and under +-100 N torso shoves at two phases of the stride, scored by falls first,
# then by how far it stayed below 1 m/s.
#
# What differs from biped2d's walk, and why:
# - the hips only reach 20 degrees (0.35 rad) behind the torso line (biped2d: 1.2 rad), so the reach
#   state cannot aim the thigh back at SIMBICON's -0.7: the torso leans forward instead (-0.155), which
#   gives the thigh room and, with the lighter torso (10.7 of 28.5 kg), drives the gait forward;
# - the ankle motor gives 20 N m at most (biped2d: 300): the stance ankle cannot push the body on, so
#   the forward lean and the balance feedback do that work, and the ankle gains saturate at 0.11 rad;
# - the knee motor gives 50 N m (gear 50): kp 500 is a near bang-bang knee, which the swing tuck needs.
version: 1
name: dm_walker_walk
description: >-
  A two-state SIMBICON walk, mirrored, on dm_control's planar walker (28.5 kg): a timed lift with the
  swing knee tucked, then a reach that waits for touch-down, torso leaning forward. From rest on flat
  ground: 21.8 m in 20 s (1.09 m/s), 50 steps, no fall; rides out +-100 N x 0.1 s torso shoves every
  2 s at any phase tried (17.3-18.1 m in 20 s); falls under +-150 N. Also walks 20 s through the
  shipped scenarios ball (3 kg at 8 m/s), step-up (5 cm), step-down (10 cm) and slope-up (5 degrees,
  0.58 m/s); falls on slope-down (10 degrees) and under pushes.yaml's +-600 N, sized for biped2d.
model:
  name: dm_walker
  package: dm_control
  mjcf: suite/walker.xml
  root: {forward: rootx, up: rootz, pitch: {joint: rooty, sign: -1}}
  legs:
    left: {hip: left_hip, knee: left_knee, ankle: left_ankle, foot: left_foot}
    right: {hip: right_hip, knee: right_knee, ankle: right_ankle, foot: right_foot}
# 1 ms instead of the model's 2.5 ms, keeping its Euler integrator: the step at which the search ran,
# with room for its stiff joints (knee kd 50; at 2.5 ms a free ankle already chatters at kd >= 30). The
# figures below are converged: at 0.5 ms this file walks 21.9 m in 20 s and rides out the same shoves;
# at the model's own 2.5 ms it still walks (21.5 m). implicitfast would give the same run to the last
# digit here: MuJoCo's Euler already treats joint damping implicitly and the motors have no velocity term.
physics: {timestep: 0.001}
units: radians
symmetric: true        # half a cycle; played again mirrored with the right leg as stance
interpolation: hold    # SIMBICON: hold each key pose for the whole state
gains:                 # [N m/rad], [N m s/rad]; found by the search, kd = kp / 10 throughout
  torso: {kp: 246.1, kd: 24.61}  # world-frame servo through the stance hip (motor 100 N m)
  hip: {kp: 246.2, kd: 24.62}    # the swing hip in the world frame (motor 100 N m)
  knee: {kp: 500, kd: 50}        # saturates the 50 N m motor at 0.1 rad: a firm tuck and a straight landing
  ankle: {kp: 182, kd: 18.2}     # saturates the 20 N m motor at 0.11 rad
states:
  - name: lift          # swing the thigh forward with the knee tucked; the stance leg carries the body
    duration: 0.285     # [s] sets the rhythm (biped2d's 0.3)
    exit: timeout
    stance: left
    balance: {cd: 0.0, cv: 0.147}  # speed feedback on the swing hip: damps speed changes after shoves
    targets:
      torso: -0.155       # [rad] forward lean: room for the hip behind the torso, and the drive
      swing_hip: 0.443    # [rad] world frame: thigh forward (hip angle 0.60 of its 1.75 rad)
      swing_knee: -0.746  # [rad] tucked: the foot clears the ground
      swing_ankle: 0.267  # [rad] toe up: the toe does not scuff
      stance_knee: -0.091  # [rad] a slight bend absorbs the landing
      stance_ankle: 0.13  # [rad] toe up tilts the stance shin forward
  - name: reach         # straighten the swing leg and wait for touch-down
    duration: 1.0       # [s] the longest wait; the state ends at touch-down (about 0.11 s in)
    exit: swing_contact
    stance: left
    balance: {cd: 2.0, cv: 0.0}  # [rad/m] foot placement against the body's lead over the stance ankle
    targets:
      torso: -0.155
      swing_hip: -0.379   # [rad] aimed back (hip angle -0.22, inside the -0.35 limit); cd d is added
      swing_knee: -0.119  # [rad] nearly straight to land on
      swing_ankle: -0.091
      stance_knee: -0.055
      stance_ankle: 0.283  # [rad] toe up: the stance shin leans on over the foot
