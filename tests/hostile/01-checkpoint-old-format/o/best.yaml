# Gains found by fsmtool optimize from machine 'stand': generation 1, 3 evaluations, cost 0.522
version: 1
name: "stand"
description: "Stand still on both feet: legs straight, shins tilted slightly forward so that the centre of mass sits over the middle of the feet, torso leaning a little forward. Holds 20 s with a few cm of drift and rides out +-200 N torso pushes of 0.1 s."
model: "biped2d"
units: radians
symmetric: false
interpolation: hold
balance: {cd: 0.0, cv: 0.0}
gains:
  torso: {kp: 1109.24, kd: 127.952}
  hip: {kp: 331.264, kd: 20.292}
  knee: {kp: 393.624, kd: 34.299}
  ankle: {kp: 851.214, kd: 119.046}
states:
  - name: "stand"
    exit: never
    stance: both
    targets: {torso: -0.03, stance_knee: 0.0, stance_ankle: 0.02}
