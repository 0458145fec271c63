# yaml-language-server: $schema=../../../schemas/machine.schema.json
# A warning on purpose: the shipped walk (machines/walk.yaml) at a 4 ms step with its ankle kd raised to
# 60. The foot the ankle servo swings is light (0.057 kg m^2 about the ankle, armature included), so
# kd dt / I = 4.2 is past the Euler step's stability bound 2: each step's correction overshoots the last.
# Simulated 4 s, the ankles' torque flips sign 140 times a second and sits at the motor's 300 N m 55 % of
# the time (with kd 20, kd dt / I = 1.4: 15 flips a second, never at the limit).
version: 1
name: gain_unstable
model: biped2d
physics: {timestep: 0.004}
symmetric: true
gains:
  torso: {kp: 394, kd: 39.4}
  hip: {kp: 378, kd: 37.8}
  knee: {kp: 338, kd: 33.8}
  ankle: {kp: 239, kd: 60}
states:
  - name: lift
    duration: 0.3
    stance: left
    balance: {cd: 0.0, cv: 0.261}
    targets: {torso: 0.0238, swing_hip: 0.502, swing_knee: -1.32, swing_ankle: 0.211, stance_knee: -0.118,
              stance_ankle: 0.383}
  - name: reach
    duration: 1.0
    exit: swing_contact
    stance: left
    balance: {cd: 1.94, cv: 0.0}
    targets: {torso: 0.0238, swing_hip: -0.998, swing_knee: -0.0674, swing_ankle: 0.148, stance_knee: -0.146,
              stance_ankle: 0.165}
