# yaml-language-server: $schema=../../schemas/machine.schema.json
#
# A two-state SIMBICON walk, mirrored, on gymnasium's Walker2d (envs/mujoco/assets/walker2d_v5.xml,
# read from the installed gymnasium package: install fsmtool[models]). Bound like stand.yaml.
#
# Walker2d's hips range -150..0 degrees: a thigh can swing back from the torso's line but never
# forward of it. The swing hip's target is a world-frame thigh angle, torso pitch + hip angle, so
# the thigh can reach at most the torso's own pitch. Leaning the torso FORWARD (torso < 0) puts
# every thigh behind vertical: both feet stay behind the hips and no step can catch the body. The
# walk therefore leans the torso BACK (+0.46 rad, 26 degrees), which lets the swing thigh reach
# +0.36 rad forward. The torso is only 3.7 of 23.7 kg, so the lean moves the centre of mass by 1 cm.
# The numbers were found by a CMA-ES search over every target, both durations, cd/cv and the four
# gains (kd = kp / 10), scored on 20 s runs from four jostled starts, then rounded and re-measured.
version: 1
name: walker2d_walk
description: >-
  A two-state SIMBICON walk on gymnasium's Walker2d (23.7 kg) with the torso leaning back 0.46 rad,
  the only way its hips (-150..0 degrees) let a thigh swing forward of vertical. Walks 20 s without
  falling: 33.6 m, 1.68 m/s, 53 steps, flight 0.5 % (nearly all of it the drop from the start pose);
  30 s: 51.6 m, 79 steps; from jostled starts (0.01 rad, 4 seeds) 33.6-33.8 m in 20 s. The torso pitch peaks at 0.73 rad, short of the 1 rad fall rule.
  Rides out one +50 N and one -50 N torso push (0.1 s); the third push, 3 s later, topples it.
model:
  name: walker2d
  package: gymnasium
  mjcf: envs/mujoco/assets/walker2d_v5.xml
  root: {forward: rootx, up: rootz, pitch: {joint: rooty, sign: -1}}
  legs:
    left: {hip: thigh_left_joint, knee: leg_left_joint, ankle: foot_left_joint, foot: foot_left}
    right: {hip: thigh_joint, knee: leg_joint, ankle: foot_joint, foot: foot}
units: radians
symmetric: true        # half a cycle; played again mirrored with the right leg as stance
interpolation: hold    # SIMBICON: hold each key pose for the whole state
gains:
  # Every motor gives 100 N m at most (gear 100 on ctrl -1..1); the stance hip, which takes
  # -tau_torso - tau_swing_hip, saturates at the landings.
  torso: {kp: 498, kd: 49.8}
  # A soft swing hip: it does not reach the lift target within the 0.3 s state (validate warns
  # feasibility.pd-settling, rightly), and the walk relies on that: 100/10 still walks (29.4 m in
  # 20 s), 200/20 and stiffer throw the torso back past 1 rad within 2.3 s.
  hip: {kp: 125, kd: 12.5}
  knee: {kp: 403, kd: 40.3}
  ankle: {kp: 382, kd: 38.2}
states:
  - name: lift          # push off and swing the thigh forward, knee tucked to clear the ground
    duration: 0.3       # [s] the rhythm: 0.25 walks 24.6 m in 20 s, 0.35 falls at 5.7 s
    exit: timeout
    stance: left
    balance: {cd: 0.0, cv: 0.51}  # speed feedback on the swing hip: cv 0 walks only 15 m in 20 s
    targets:
      torso: 0.46         # [rad] leaning BACK: the thighs' forward limit is the torso's line; with the
                          # hip targets moved along, 0.5 walks 27.8 m, 0.4 and 0.3 fall within 4 s
      swing_hip: 0.36     # [rad] world frame: thigh forward; hip joint 0.36 - 0.46 = -0.10
      swing_knee: -1.05   # [rad] tucked: the long capsule foot clears the ground
      swing_ankle: 0.59   # [rad] toe up, so the toe (0.26 m in front of the ankle) does not scuff
      stance_knee: -0.34  # [rad] a crouched stance leg
      stance_ankle: 0.43  # [rad] toe up tilts the stance shin forward: pushes the body on
  - name: reach         # straighten the swing leg and wait for touch-down
    duration: 0.65      # [s] the longest wait; the state normally ends at touch-down
    exit: swing_contact
    stance: left
    balance: {cd: -0.21, cv: -0.06}  # small and slightly negative: cd 0 walks 31 m in 20 s, cd 1
                                     # 24 m, cd 2 12 m (the foot lands further ahead and brakes)
    targets:
      torso: 0.46
      swing_hip: -0.11    # [rad] world frame, aimed back (hip joint -0.57); the soft hip lags behind
      swing_knee: -0.1    # [rad] a nearly straight leg to land on
      swing_ankle: 0.06
      stance_knee: -0.12
      stance_ankle: -0.02
