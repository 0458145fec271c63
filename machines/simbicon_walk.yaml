# yaml-language-server: $schema=../schemas/machine.schema.json
#
# The published SIMBICON 2D walk, typed in unchanged from Table 1 of Yin, Loken and van de Panne,
# "SIMBICON: Simple Biped Locomotion Control", SIGGRAPH 2007. Nothing here is tuned for fsmtool: the
# biped2d model follows the paper's planar biped (masses, lengths, angle convention), so the table
# applies as written. Keep it that way: this file is the reference that the convention is right.
version: 1
name: simbicon_walk
description: >-
  SIMBICON's published 2D walk (Yin et al. 2007, Table 1), unchanged: a timed lift-off state, then a
  swing state that ends when the swing foot touches down. About 1 m/s on flat ground.
model: biped2d
units: radians
symmetric: true        # the table lists half a cycle; the interpreter mirrors it for the other leg
interpolation: hold    # SIMBICON holds each key pose for the whole state
gains:                 # the paper uses kp 300 / kd 30 on every joint
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: lift          # state 1: push off, swing the thigh forward with a bent knee
    duration: 0.3
    exit: timeout
    stance: left
    balance: {cd: 0.0, cv: 0.2}
    targets:
      torso: 0.0
      swing_hip: 0.4
      swing_knee: -1.1
      swing_ankle: 0.2
      stance_knee: -0.05
      stance_ankle: 0.2
  - name: reach         # state 2: straighten the swing leg and wait for its touch-down
    duration: 1.0       # the paper gives no limit; 1 s is a generous longest wait
    exit: swing_contact
    stance: left
    balance: {cd: 2.2, cv: 0.0}
    targets:
      torso: 0.0
      swing_hip: -0.7
      swing_knee: -0.05
      swing_ankle: 0.2
      stance_knee: -0.1
      stance_ankle: 0.2
