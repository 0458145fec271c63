# yaml-language-server: $schema=../../../schemas/machine.schema.json
# Anchors share gains; a merge key (<<) reuses a state template.
version: 1
name: anchors
gains:
  torso: &stiff {kp: 500, kd: 50}
  hip: *stiff
  knee: *stiff
  ankle: {kp: 300, kd: 30}
symmetric: true
interpolation: linear
initial: push
feasibility: {velocity_limit: {knee: 15, hip: 10}, ground_tolerance: 0.02}
states:
  - &step
    name: lift
    duration: 0.25
    targets: {torso: -0.05, swing_hip: 0.6, swing_knee: -1.0, swing_ankle: 0.3}
  - <<: *step
    name: push
    exit: swing_contact
    duration: 0.5
    gains:
      swing_ankle: {kp: 100, kd: 10}
    balance: {cv: 0.3}
    next: lift
