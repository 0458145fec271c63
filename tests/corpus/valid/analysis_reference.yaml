# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: walk-reference
description: The minimal walk scored against the children of Schwartz et al. 2008, the band nearest its speed.
analysis: {reference: schwartz2008}
symmetric: true
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
balance: {cd: 0.0, cv: 0.2}
states:
  - name: lift
    duration: 0.3
    stance: left
    targets: {torso: 0.0, swing_hip: 0.5, swing_knee: -1.1, swing_ankle: 0.6, stance_knee: -0.05}
  - name: strike
    duration: 0.6
    exit: swing_contact
    targets:
      swing_hip: -0.1
      swing_knee: -0.05
      stance_knee: -0.1
      swing_ankle: 0.15
