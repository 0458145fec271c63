version: 1
name: extreme-gains
gains:
  torso: {kp: 1e308, kd: 1e-300}
  hip: {kp: 1e-300, kd: 1e308}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 1000, kd: 100}
states:
  - name: lift
    duration: 1e308
    targets: {torso: 0, swing_hip: 0.5, swing_knee: -1.0}
  - name: plant
    duration: 1e-300
    targets: {torso: 0, swing_hip: -0.2}
