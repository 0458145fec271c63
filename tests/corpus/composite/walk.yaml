version: 1
name: simbicon_walk
symmetric: true
gains: {torso: {kp: 300, kd: 30}, hip: {kp: 300, kd: 30}, knee: {kp: 300, kd: 30}, ankle: {kp: 300, kd: 30}}
states:
  - name: lift
    duration: 0.3
    exit: timeout
    balance: {cd: 0.0, cv: 0.2}
    targets: {torso: 0.0, swing_hip: 0.4, swing_knee: -1.1, swing_ankle: 0.2, stance_knee: -0.05, stance_ankle: 0.2}
  - name: strike
    duration: 1.0
    exit: swing_contact
    balance: {cd: 2.2, cv: 0.0}
    targets: {torso: 0.0, swing_hip: -0.7, swing_knee: -0.05, swing_ankle: 0.2, stance_knee: -0.1, stance_ankle: 0.2}
