# yaml-language-server: $schema=../../schemas/machine.schema.json
#
# dm_control 1.0.52's humanoid (dm_control/suite/humanoid.xml, read from the installed package, not
# copied) standing: issue 22's shipped stand. Bound as tests/humanoid/dm_humanoid_stand.yaml
# (docs/models.md, "Binding a humanoid"): free-joint root, the 9 abdomen and arm hinges held, on the
# ground at the start, the tilted ankle_x axes within axis_tolerance, the ankles' zero offset for a flat
# foot. What differs from that quiet stand, and why:
# - In double support the stance hips only carry the torso's servo, so a sway of both legs together
#   (legs and pelvis a parallelogram) is resisted by the ankles alone, and this model's ankles give
#   20 N m (gear 20): with the legs parallel a 75 N x 0.1 s side push on the torso tipped it over. The
#   start pose splays both legs 0.228 rad outwards (hip_x) with the feet set flat (ankle_x): the legs
#   make an A-frame, and a sideways sway of a level pelvis then has to shorten one leg, which the knees
#   and the stiff torso-roll servo (8778 N m/rad, through the hips' 40 N m motors) resist. The ankle-roll
#   servo is soft (42/2.1) so that it does not tip the splayed feet onto their edges.
# - Front and back: the torso servo is soft (64/31), the waist held stiffer (552 N m/rad), the ankles
#   near bang-bang (kp 3027, kd 1.27, within the 5 ms step's stability bound: the motors saturate at
#   20 N m within 0.007 rad).
# The numbers come from throwaway random and local searches (about 1500 candidates), scored by how long
# they stood quietly and in machines/scenarios/humanoid-stand-pushes.yaml (also shifted by 0.5 s and with
# the signs flipped). Issue 22's must-hold is NOT met: it falls in that scenario at 11.7 s. No candidate
# found held single +100 N and -100 N x 0.1 s pushes along x both: the 20 N m ankles (a centre of
# pressure at most 0.1 m from the ankles under the 400 N weight) are the limit the search ran into.
version: 1
name: dm_humanoid_stand
description: >-
  Stand on both feet on dm_control's humanoid (40.8 kg, 20 N m ankles): legs splayed 0.23 rad, back and
  arms held, the trunk servo soft. Measured on the numpy step: stands 20 s (drift 0.046 m); stands 20 s
  under +-100 N x 0.1 s side pushes on the torso every 2 s (humanoid-stand-pushes.yaml's side pushes
  alone; single side pushes of +-150 N held); single pushes from behind (+x) held up to 120 N, but one
  from the front (-x) of 60 N x 0.1 s topples it backwards; in humanoid-stand-pushes.yaml (front and
  side, +-100 N) it falls at 11.7 s.
model:
  name: dm_humanoid
  package: dm_control
  mjcf: suite/humanoid.xml
  root: {free: root}
  torso: torso
  axis_tolerance: 0.48
  legs:
    left: {hip: left_hip_y, knee: left_knee, ankle: {joint: left_ankle_y, offset: 0.008},
           hip_roll: left_hip_x, ankle_roll: left_ankle_x, hip_yaw: left_hip_z, foot: left_foot}
    right: {hip: right_hip_y, knee: right_knee, ankle: {joint: right_ankle_y, offset: 0.008},
            hip_roll: right_hip_x, ankle_roll: right_ankle_x, hip_yaw: right_hip_z, foot: right_foot}
  held:
    - {joint: abdomen_z, kp: 552.008, kd: 29.15}
    - {joint: abdomen_y, kp: 552.008, kd: 30.05}
    - {joint: abdomen_x, kp: 552.008, kd: 16.86}
    - {joint: right_shoulder1, kp: 50, kd: 5}
    - {joint: right_shoulder2, kp: 50, kd: 5}
    - {joint: right_elbow, kp: 50, kd: 5}
    - {joint: left_shoulder1, kp: 50, kd: 5}
    - {joint: left_shoulder2, kp: 50, kd: 5}
    - {joint: left_elbow, kp: 50, kd: 5}
  # the legs splayed outwards (hip_x: abduction is negative on both hips) with the feet flat (ankle_x)
  start:
    on_ground: true
    pose:
      - {joint: right_hip_x, angle: -0.228}
      - {joint: left_hip_x, angle: -0.228}
      - {joint: right_ankle_x, angle: 0.251}
      - {joint: left_ankle_x, angle: -0.251}
units: radians
symmetric: false
interpolation: hold
gains:
  torso: {kp: 64.488, kd: 31.363}
  torso_roll: {kp: 8778.373, kd: 180.518}
  heading: {kp: 62.096, kd: 38.91}
  hip: {kp: 200, kd: 20}
  hip_roll: {kp: 200, kd: 20}
  hip_yaw: {kp: 50, kd: 5}
  knee: {kp: 204.051, kd: 19.403}
  ankle: {kp: 3027.38, kd: 1.271}
  ankle_roll: {kp: 42.11, kd: 2.11}
states:
  - name: stand
    exit: never
    stance: both
    targets:
      torso: 0.009
      stance_knee: -0.043
      stance_ankle: -0.034
      stance_ankle_roll: 0.0
