version: 1
name: tiny-gains
symmetric: true
gains:
  torso: {kp: 1e-300, kd: 1e-300}
  hip: {kp: 1e-300, kd: 1e-300}
  knee: {kp: 10000, kd: 1000}
  ankle: {kp: 10000, kd: 1000}
states:
  - name: lift
    duration: 0.01
    targets: {torso: 0, swing_hip: 0.5, swing_knee: -1.0}
  - name: plant
    duration: 3600
    exit: swing_contact
    targets: {torso: 0, swing_hip: -0.2}
