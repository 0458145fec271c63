# yaml-language-server: $schema=../schemas/machine.schema.json
#
# fsmtool's push-proof run: machines/run.yaml retuned by fsmtool optimize with
# machines/searches/robust_run.yaml (CMA-ES over every target, both state durations, cd/cv and the
# default gains; 145 evaluations of 20 s, trained on flat ground, on +-400 N torso pushes every 2 s and
# on +-450 N pushes at other times, backwards first; judged on pushes at times it never saw and on
# 5 cm steps up and down). The shipped run falls at the third +-400 N push (6.4 s); this one, measured
# with 20 s runs, holds alternating pushes up to +-1500 N every 2 s (falls at the first of +-2000 N) and
# a 3 kg ball at 8 m/s, at 0.07 m/s less than the shipped run. What changed: the torso leans further
# back, the swing hip and the ankles are stiffer, and the foot is placed less far ahead of a leading
# body (cd -0.52).
version: 1
name: run_robust
description: >-
  A symmetric two-state run with flight phases: throw the swing thigh far forward with the knee
  tucked, then half extend the leg to land while the stance leg pushes off. About 2.6 m/s on flat
  ground with both feet off the ground 45 % of the time; rides out +-400 N torso pushes every 2 s (and
  up to +-1500 N), a 3 kg ball at 8 m/s, and 5 and 10 cm steps up or down. Measured with 20 s runs
  from rest.
model: biped2d
units: radians
symmetric: true        # throw, land with the left leg as stance; then both again mirrored
interpolation: hold
gains:
  # At running speed the 70 kg torso sags far forward with 300/30: it needs about 1000/100. The search
  # kept kp and took off some damping.
  torso: {kp: 906.12, kd: 76.905}
  # A stiffer swing hip (run.yaml: 440/44) brings the leg to its target within the short states, also
  # right after a push.
  hip: {kp: 513.27, kd: 57.852}
  # The hard tuck of the swing knee asks for the full 500 N m of the knee motor.
  knee: {kp: 570.13, kd: 52.665}
  # Stiffer ankles than run.yaml's 190 but barely damped: the stance foot holds its angle when a push
  # rocks the body, and still settles flat at landing.
  ankle: {kp: 312.29, kd: 17.27}
# Speed feedback (cv) damps the running speed after a push; the negative cd places the foot less far
# ahead when the body leads, which keeps the run from braking itself into a walk. The search moved both
# further (run.yaml: cd -0.373, cv 0.138).
balance: {cd: -0.52364, cv: 0.18168}
states:
  - name: throw         # swing thigh far forward, knee tucked hard; the stance leg carries, straight
    duration: 0.2546    # [s] timed, not swing_contact: a contact exit would end the state at the
                        # first touch and work against flight
    exit: timeout
    stance: left
    targets:
      torso: 0.1421       # [rad] back (8 degrees): the violent forward swing pitches the torso forward
      swing_hip: 1.7127   # [rad] world frame: far forward; the jump from land's 0.38 drives the body on
      swing_knee: -2.3301 # [rad] tucked hard: the shank swings through fast and clears the ground
      swing_ankle: 0.62779
      stance_knee: -0.052365
      stance_ankle: 0.059264
  - name: land          # half extend the swing leg, thigh back near vertical, to land under the body
    duration: 0.2593
    exit: timeout
    stance: left
    targets:
      torso: 0.10179
      swing_hip: 0.37788  # [rad] the landing leg just ahead of the hip
      swing_knee: -1.1324 # [rad] still bent: the landing is absorbed by the knee, not the torso
      swing_ankle: 0.73036
      stance_knee: -0.022673  # [rad] nearly straight: the stance leg pushes off to the end of the state
      stance_ankle: 0.18723
