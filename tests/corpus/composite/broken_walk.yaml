version: 1
name: broken_walk
symmetric: true
gains: {torso: {kp: 300, kd: 30}, hip: {kp: 300, kd: 30}, knee: {kp: 300, kd: 30}, ankle: {kp: 300, kd: 30}}
states:
  - name: lift
    duraton: 0.3
    targets: {torso: 0.0, swing_hip: 0.4}
