# yaml-language-server: $schema=../../schemas/machine.schema.json
#
# gymnasium's Walker2d (envs/mujoco/assets/walker2d_v5.xml, read from the installed gymnasium package:
# install fsmtool[models]) standing still. The model is bound by name: its root joints rootx/rootz/rooty
# and each leg's hip, knee and ankle. Walker2d's unsuffixed leg (thigh, leg, foot) is its right leg by
# its own comment; the *_left bodies are the left one. Both legs lie in the plane y = 0, so the names
# only decide which leg `stance: left` means.
#
# Signs: the leg hinges turn about -y like fsmtool's convention (sign +1, found from the axis); the root
# pitch rooty turns about +y, so fsmtool reads it with sign -1 (found from the axis; written here to
# show it). No offsets: every hinge's zero is the upright pose with straight legs.
#
# The model starts from qpos0 with the feet 4 cm above the floor: the biped drops onto its feet in
# 0.09 s (counted as its first two foot strikes) and then leans into its pose.
version: 1
name: walker2d_stand
description: >-
  Stand still on both feet on gymnasium's Walker2d (23.7 kg): legs straight, shins tilted 0.1 rad
  forward and the torso leaning 0.1 rad forward so that the centre of mass sits over the feet rather
  than over their rounded heels. Holds 20 s: the centre of mass moves 6 cm forward into that pose in
  the first second, then stays put to the millimetre. Rides out +-50 N torso pushes of 0.1 s every 2 s; a 100 N push topples it.
model:
  name: walker2d
  package: gymnasium
  mjcf: envs/mujoco/assets/walker2d_v5.xml
  root: {forward: rootx, up: rootz, pitch: {joint: rooty, sign: -1}}
  legs:
    left: {hip: thigh_left_joint, knee: leg_left_joint, ankle: foot_left_joint, foot: foot_left}
    right: {hip: thigh_joint, knee: leg_joint, ankle: foot_joint, foot: foot}
units: radians
symmetric: false       # a single pose, nothing to mirror
interpolation: hold
gains:
  # Every motor gives 100 N m at most (gear 100 on ctrl -1..1). The torso is only 3.7 of 23.7 kg:
  # the legs (feet 3.2 kg each) carry most of the mass, so 300/30 holds it easily.
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  # Straight knees rest on their limit (0 rad).
  knee: {kp: 300, kd: 30}
  # The body is an inverted pendulum of about m g h = 23.7 kg x 9.81 x 0.45 m = 105 N m/rad on two
  # ankles; 100/10 per ankle stands quietly but a 50 N push tips it, 300/30 rides it out.
  ankle: {kp: 300, kd: 30}
states:
  - name: stand
    exit: never         # a held pose: no successor, no duration
    stance: both        # both hips share the torso torque; both legs take the stance_* targets
    targets:
      # With every target 0 the centre of mass sits 1.5 cm in front of the ankles, i.e. right over the
      # rounded heel of the capsule foot (which reaches 0.26 m in front of the ankle and 0.06 m
      # behind it): a 20 N push from the front tips the body over backwards.
      torso: -0.1        # [rad] slight forward lean; the hips then sit on their limit (0), which
                         # Walker2d's hip range (-150..0 degrees) allows
      stance_knee: 0.0
      stance_ankle: 0.1  # [rad] toe up: both shins tilt forward, the centre of mass moves over the feet
