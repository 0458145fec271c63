# yaml-language-server: $schema=../../../schemas/machine.schema.json
# Broken on purpose: in state 'sink' the stance knee bends to -0.8 rad while the swing leg stays straight
# under the hip, so the swing foot would have to be well below the floor.
version: 1
name: swing_foot_through_floor
model: biped2d
symmetric: true
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: lift
    duration: 0.3
    stance: left
    targets: {swing_hip: 0.4, swing_knee: -1.1, swing_ankle: 0.2, stance_knee: -0.05, stance_ankle: 0.2}
  - name: sink
    duration: 1.0
    exit: swing_contact
    stance: left
    targets: {swing_hip: 0.0, swing_knee: 0.0, swing_ankle: 0.0, stance_knee: -0.8, stance_ankle: 0.4}
