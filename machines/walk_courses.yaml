# yaml-language-server: $schema=../schemas/machine.schema.json
#
# Issue 24's course walk: machines/walk_rough.yaml retuned by fsmtool optimize in stages over random
# courses drawn afresh each generation (drops up to 0.2 m, steps up to 0.1 m, slopes up to +-8 deg, a
# change every 1-3 m); CMA-ES over every key-pose angle, the lift duration, both states' cd and cv and
# the default gains, the fall weighted 2000 and a speed floor of 0.7 m/s:
#   stage 1 machines/searches/walk_courses.yaml   (from walk_rough, 8 courses of 14 s, seed 0): 75.0 %
#   stage 2 machines/searches/walk_courses_2.yaml (from stage 1, 12 courses of 20 s, seed 2): not used
#   stage 3 machines/searches/walk_courses_3.yaml (from stage 1, 16 courses of 20 s, seed 3): 91.5 %
#   stage 4 machines/searches/walk_courses_4.yaml (from stage 3, 16 courses of 20 s, seed 4): this walk
# Measured with `fsmtool stress machines/walk_courses.yaml --no-map --courses 200 --seed 1` (a stream no
# search trained on): 184 of 200 crossed, 92.0 % (95 % interval 87.4-95.0 %); walk_rough.yaml crosses
# 22 % (seed 0), walk.yaml 16 %. Issue 24 asks for 95 %: not met.
# `fsmtool validate` warns twice (feasibility.pd-settling): by the one-joint PD estimate the swing hip
# and ankle, damped at the default kd of about 60, do not reach 90 % of their 'lift' key pose in the
# state's 0.27 s. Lowering that damping in 'lift' (hip 40, ankle 30) crossed 129 of the 200 courses,
# stiffening them instead (hip 500, ankle 600) 147: the measured walk is kept, warnings and all.
# The comments below are walk_rough.yaml's: the numbers are the search's.
version: 1
name: walk_courses
description: >-
  A two-state SIMBICON walk, mirrored, tuned on random courses: crosses 184 of 200 held-out random
  courses of 20 s (92.0 %, seed 1: drops up to 0.2 m, steps up to 0.1 m, slopes up to +-8 degrees, a
  change every 1-3 m), about 1.07 m/s on flat ground.
model: biped2d
units: radians
symmetric: true        # half a cycle; played again mirrored with the right leg as stance
interpolation: hold    # SIMBICON: hold each key pose for the whole state
gains:
  torso: {kp: 894.35, kd: 70.436}  # world-frame servo, stiffer than walk.yaml's 394/39.4
  hip: {kp: 269.19, kd: 59.198}    # the swing hip (world frame), softer and better damped than walk.yaml's
  knee: {kp: 351.55, kd: 23.373}  # near the paper's 300
  ankle: {kp: 260.86, kd: 63.989}  # stiffer than walk.yaml's 239/23.9; 5 and 10 degree slopes still walked
states:
  - name: lift          # push off and swing the thigh forward, knee tucked to clear the ground
    duration: 0.27126   # [s] sets the rhythm
    exit: timeout
    stance: left
    balance: {cd: 0.38864, cv: 0.47091}  # speed feedback on the swing hip: damps speed changes after pushes
    targets:
      torso: 0.038727       # [rad] near upright; leaning forward (< 0) walks faster, back slower
      swing_hip: 0.52696    # [rad] world frame: thigh further forward than walk.yaml's 0.50
      swing_knee: -1.4211   # [rad] tucked: the foot clears the ground
      swing_ankle: 0.30988
      stance_knee: -0.11135  # [rad] a slight bend
      stance_ankle: 0.34362   # [rad] toe up tilts the stance shin forward: pushes the body on
  - name: reach         # straighten the swing leg and wait for touch-down
    duration: 1.0       # [s] the longest wait; the state normally ends at touch-down (later after a drop)
    exit: swing_contact
    stance: left
    balance: {cd: 1.9277, cv: 0.26642}  # foot placement against the body's lead and speed (cv: none in walk.yaml)
    targets:
      torso: 0.026856       # [rad] leaning back while the swing foot reaches (walk.yaml: 0.024)
      swing_hip: -1.0259     # [rad] aimed back; cd d + cv v are added, so the foot lands ahead when the body leads
      swing_knee: -0.094658 # [rad] nearly straight: the foot reaches a lower ground
      swing_ankle: 0.15321
      stance_knee: -0.11097  # [rad] more bent than walk.yaml's -0.15: the landing leg is already flexed
      stance_ankle: 0.20395
