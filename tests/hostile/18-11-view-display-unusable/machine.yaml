version: 1
name: stand
gains:
  torso: {kp: 1000, kd: 100}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 1000, kd: 100}
states:
  - name: stand
    exit: never
    stance: both
    targets: {torso: -0.03, stance_knee: 0.0, stance_ankle: 0.02}
