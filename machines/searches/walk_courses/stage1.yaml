# yaml-language-server: $schema=../../../schemas/machine.schema.json
#
# Issue 24's course walk, stage 1's best: machines/searches/walk_courses.yaml run from walk_rough.yaml.
# Found by fsmtool optimize, search 'walk_courses': generation 10, 121 evaluations, training cost 13.28
# Crosses 41 of 50 held-out random courses of `fsmtool stress --seed 1` (82 %), 0.89 m/s. The
# comments below are walk_rough.yaml's: the numbers are the search's.
version: 1
name: walk_courses_stage1
description: "A two-state SIMBICON walk, mirrored: a timed lift with the swing knee tucked, then a reach that waits for touch-down. Found by fsmtool optimize (search 'walk_courses', cma, 121 evaluations of 14 s, seed 0) from 'walk_rough'. Training set (flat, courses[1]#1, courses[1]#2, courses[1]#3, courses[1]#4, courses[1]#5, courses[1]#6, courses[1]#7, courses[1]#8): cost 451.2 -> 13.28, falls 3/9 -> 0/9, mean speed 1.19 -> 0.89 m/s. Heldout set (courses[0]#1, courses[0]#2, courses[0]#3, courses[0]#4, courses[0]#5, courses[0]#6, courses[0]#7, courses[0]#8): cost 625.8 -> 206.9, falls 5/8 -> 2/8, mean speed 1.13 -> 0.87 m/s."
model: biped2d
units: radians
symmetric: true        # half a cycle; played again mirrored with the right leg as stance
interpolation: hold    # SIMBICON: hold each key pose for the whole state
gains:
  torso: {kp: 612.44, kd: 74.465}  # world-frame servo, stiffer than walk.yaml's 394/39.4
  hip: {kp: 260.64, kd: 42.962}    # the swing hip (world frame), softer and better damped than walk.yaml's
  knee: {kp: 265.07, kd: 27.368}  # near the paper's 300
  ankle: {kp: 280.89, kd: 42.053}  # stiffer than walk.yaml's 239/23.9; 5 and 10 degree slopes still walked
states:
  - name: lift          # push off and swing the thigh forward, knee tucked to clear the ground
    duration: 0.29037   # [s] sets the rhythm
    exit: timeout
    stance: left
    balance: {cd: 0.23507, cv: 0.33357}  # speed feedback on the swing hip: damps speed changes after pushes
    targets:
      torso: 0.031235       # [rad] near upright; leaning forward (< 0) walks faster, back slower
      swing_hip: 0.57103    # [rad] world frame: thigh further forward than walk.yaml's 0.50
      swing_knee: -1.4365   # [rad] tucked: the foot clears the ground
      swing_ankle: 0.27713
      stance_knee: -0.083874  # [rad] a slight bend
      stance_ankle: 0.32509   # [rad] toe up tilts the stance shin forward: pushes the body on
  - name: reach         # straighten the swing leg and wait for touch-down
    duration: 1.0       # [s] the longest wait; the state normally ends at touch-down (later after a drop)
    exit: swing_contact
    stance: left
    balance: {cd: 2.0418, cv: 0.41046}  # foot placement against the body's lead and speed (cv: none in walk.yaml)
    targets:
      torso: 0.0061154       # [rad] leaning back while the swing foot reaches (walk.yaml: 0.024)
      swing_hip: -1.0136     # [rad] aimed back; cd d + cv v are added, so the foot lands ahead when the body leads
      swing_knee: -0.11688 # [rad] nearly straight: the foot reaches a lower ground
      swing_ankle: 0.17106
      stance_knee: -0.10434  # [rad] more bent than walk.yaml's -0.15: the landing leg is already flexed
      stance_ankle: 0.19078
