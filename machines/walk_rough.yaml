# yaml-language-server: $schema=../schemas/machine.schema.json
#
# fsmtool's rough-terrain walk: machines/walk.yaml retuned by fsmtool optimize with
# machines/searches/terrain_walk.yaml (CMA-ES over every target, the lift duration, both states' cd/cv
# and the default gains; 193 evaluations of 16 s, seed 1), every candidate simulated on flat ground,
# under +-500 N pushes and over five courses of three 20 cm step-downs 1.2-1.9 m apart followed by
# 6 degree slopes, and judged on courses it never saw. The shipped walk falls at the first or second
# 20 cm step of every such course; this one crosses the target course (scenarios/step-down-course.yaml)
# and 11 of 14 shifted copies of it (20 and 15 cm), single drops of up to 30 cm, and still rides out
# the shipped walk's pushes, ball, 5 cm steps and slopes. It loses one margin: a 10 cm step up (the
# shipped walk crosses it) trips it.
version: 1
name: walk_rough
description: >-
  A two-state SIMBICON walk, mirrored: a timed lift with the swing knee tucked, then a reach that
  waits for touch-down. About 1.34 m/s on flat ground; crosses three 20 cm step-downs 1.5 m apart
  followed by 6 degree slopes up and down, single drops of 30 cm, rides out +-600 N pushes, 5 cm steps
  up and 10 cm down, 5 degree slopes up and 10 degrees down (measured with 20 s runs from rest). A
  10 cm step up trips it.
model: biped2d
units: radians
symmetric: true        # half a cycle; played again mirrored with the right leg as stance
interpolation: hold    # SIMBICON: hold each key pose for the whole state
gains:
  torso: {kp: 482.21, kd: 52.25}  # world-frame servo, stiffer than walk.yaml's 394/39.4
  hip: {kp: 307.72, kd: 45.369}    # the swing hip (world frame), softer and better damped than walk.yaml's
  knee: {kp: 288.47, kd: 31.313}  # near the paper's 300
  ankle: {kp: 406.99, kd: 34.319}  # stiffer than walk.yaml's 239/23.9; 5 and 10 degree slopes still walked
states:
  - name: lift          # push off and swing the thigh forward, knee tucked to clear the ground
    duration: 0.28861   # [s] sets the rhythm
    exit: timeout
    stance: left
    balance: {cd: 0.11868, cv: 0.17372}  # speed feedback on the swing hip: damps speed changes after pushes
    targets:
      torso: 0.018206       # [rad] near upright; leaning forward (< 0) walks faster, back slower
      swing_hip: 0.59092    # [rad] world frame: thigh further forward than walk.yaml's 0.50
      swing_knee: -1.3739   # [rad] tucked: the foot clears the ground
      swing_ankle: 0.2571
      stance_knee: -0.067758  # [rad] a slight bend
      stance_ankle: 0.36883   # [rad] toe up tilts the stance shin forward: pushes the body on
  - name: reach         # straighten the swing leg and wait for touch-down
    duration: 1.0       # [s] the longest wait; the state normally ends at touch-down (later after a drop)
    exit: swing_contact
    stance: left
    balance: {cd: 2.0873, cv: 0.12163}  # foot placement against the body's lead and speed (cv: none in walk.yaml)
    targets:
      torso: 0.062196       # [rad] leaning back while the swing foot reaches (walk.yaml: 0.024)
      swing_hip: -1.032     # [rad] aimed back; cd d + cv v are added, so the foot lands ahead when the body leads
      swing_knee: -0.051034 # [rad] nearly straight: the foot reaches a lower ground
      swing_ankle: 0.15558
      stance_knee: -0.19357  # [rad] more bent than walk.yaml's -0.15: the landing leg is already flexed
      stance_ankle: 0.16153
