# yaml-language-server: $schema=../../../schemas/machine.schema.json
#
# Issue 24's course walk, stage 3's best: machines/searches/walk_courses_3.yaml run from stage1.yaml
# (97 evaluations of 20 s on 16 courses a generation, seed 3). machines/walk_courses.yaml is this walk.
# The comments below are walk_rough.yaml's: the numbers are the search's.
version: 1
name: walk_courses_stage3
description: >-
  Stage 3 of issue 24's course walk: crosses 183 of 200 held-out random courses of seed 1
  (91.5 %), about 1.05 m/s.
model: biped2d
units: radians
symmetric: true        # half a cycle; played again mirrored with the right leg as stance
interpolation: hold    # SIMBICON: hold each key pose for the whole state
gains:
  torso: {kp: 896.25, kd: 66.273}  # world-frame servo, stiffer than walk.yaml's 394/39.4
  hip: {kp: 279.19, kd: 60.107}    # the swing hip (world frame), softer and better damped than walk.yaml's
  knee: {kp: 343.13, kd: 23.133}  # near the paper's 300
  ankle: {kp: 284.43, kd: 58.506}  # stiffer than walk.yaml's 239/23.9; 5 and 10 degree slopes still walked
states:
  - name: lift          # push off and swing the thigh forward, knee tucked to clear the ground
    duration: 0.27389   # [s] sets the rhythm
    exit: timeout
    stance: left
    balance: {cd: 0.39117, cv: 0.4222}  # speed feedback on the swing hip: damps speed changes after pushes
    targets:
      torso: 0.028318       # [rad] near upright; leaning forward (< 0) walks faster, back slower
      swing_hip: 0.53974    # [rad] world frame: thigh further forward than walk.yaml's 0.50
      swing_knee: -1.4291   # [rad] tucked: the foot clears the ground
      swing_ankle: 0.32177
      stance_knee: -0.10777  # [rad] a slight bend
      stance_ankle: 0.35271   # [rad] toe up tilts the stance shin forward: pushes the body on
  - name: reach         # straighten the swing leg and wait for touch-down
    duration: 1.0       # [s] the longest wait; the state normally ends at touch-down (later after a drop)
    exit: swing_contact
    stance: left
    balance: {cd: 1.942, cv: 0.25961}  # foot placement against the body's lead and speed (cv: none in walk.yaml)
    targets:
      torso: 0.01118       # [rad] leaning back while the swing foot reaches (walk.yaml: 0.024)
      swing_hip: -1.032     # [rad] aimed back; cd d + cv v are added, so the foot lands ahead when the body leads
      swing_knee: -0.12097 # [rad] nearly straight: the foot reaches a lower ground
      swing_ankle: 0.14626
      stance_knee: -0.12011  # [rad] more bent than walk.yaml's -0.15: the landing leg is already flexed
      stance_ankle: 0.19485
