# yaml-language-server: $schema=../../../schemas/machine.schema.json
# Warnings on purpose: the motion fits the limits, but state 'swing' gives its PD servos too little: a soft
# hip (kp 60) settles too slowly for a 0.9 rad step in 0.3 s, and a stiff knee (kp 3000) asks more
# torque than its 500 N m motor gives, while its heavy damping keeps it slow.
version: 1
name: pd_too_soft
model: biped2d
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 60, kd: 10}
  knee: {kp: 3000, kd: 1000}
  ankle: {kp: 300, kd: 30}
states:
  - name: back
    duration: 1.0
    stance: left
    targets: {swing_hip: -0.3, swing_knee: -0.3, stance_knee: -0.05}
  - name: swing
    duration: 0.3
    stance: left
    targets: {swing_hip: 0.6, swing_knee: -1.0, stance_knee: -0.05}
