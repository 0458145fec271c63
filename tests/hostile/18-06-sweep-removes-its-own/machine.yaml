# yaml-language-server: $schema=../schemas/machine.schema.json
#
# A quiet stand: one double-support pose held forever. Both legs are stance legs (stance: both), so
# both hips share the torque that keeps the torso upright and the stance_* targets apply to both legs.
version: 1
name: stand
description: >-
  Stand still on both feet: legs straight, shins tilted slightly forward so that the centre of mass
  sits over the middle of the feet, torso leaning a little forward. Holds 20 s with a few cm of drift
  and rides out +-200 N torso pushes of 0.1 s.
model: biped2d
units: radians
symmetric: false       # a single pose, nothing to mirror
interpolation: hold
gains:
  # The torso carries 70 of the 85 kg at 0.24 m above the hips: 300/30 lets it sway; 1000/100 holds it.
  torso: {kp: 1000, kd: 100}
  hip: {kp: 300, kd: 30}
  # Straight knees rest against their limit (0 rad), so 300/30 is enough to lock them.
  knee: {kp: 300, kd: 30}
  # The ankles alone keep the body, an inverted pendulum of about m g h = 870 N m/rad, from toppling:
  # with 300/30 it falls in about 3 s, 1000/100 per ankle stands. Above 1000/100 the damping nears
  # the stability limit of the light feet at the 0.5 ms timestep (kd dt / armature < 2).
  ankle: {kp: 1000, kd: 100}
states:
  - name: stand
    exit: never         # a held pose: no successor, no duration
    stance: both
    targets:
      torso: -0.03      # [rad] slight forward lean; 0 works too, but the body drifts back more
      stance_knee: 0.0  # [rad] straight: a bent knee (-0.05) sits the biped down backwards within 2 s
      stance_ankle: 0.02  # [rad] shins forward: the feet extend 0.15 m in front of the ankle, 0.05 m
                          # behind, so a centre of mass right over the ankles is near the back edge
