# The base of the walking push-limit measurement on KUBIR's drives
# (scripts/push_limit.py --base, docs/CAPABILITIES.md "push recovery
# walking"): scenarios/walk_drives.yaml's gait (walk_fast's preview gait,
# 0.2 m steps at 2.83 x its step times: 1.272792 s single, 0.424264 s double
# support, 1.697056 s a step; drive plan off, dc_motor) with 12 steps instead
# of 8, so the pushed stride is mid-walk and the robot walks on after it.
# One 0.2 s push on the trunk in the stride of steps 6 and 7, planned
# 9.785280-13.179392 s: step 6's double support starts at 9.785280 s
# (1.0 + 0.3 + 0.424264 + 1.272792 + 4 x 1.697056; the log's
# sig_planned_single_support falls to 0 at 9.790 s, log period 0.005 s;
# sig_support: step 6 swings the left foot from 10.209544 s, step 7 the
# right from 11.906600 s). The script sets the start (10 phases, every
# 0.339411 s from 9.785280 s: --stride-start 9.78528 --stride 3.394112) and
# the impulse. Recovered: no fall by 32 s (at least 18.9 s after the last
# phase's push ends; the walk's 12 steps end at about 24.2 s, then it
# stands). Falls come late on the drives: at 0c4bdb6, with 26 s runs, the
# ankle-only measurement's 116 falls came 1.5-7.7 s after the push (the
# latest at 19.2 s: a 19 s run had called that push recovered), with
# stepping 113 falls 1.4-13.4 s after it, the latest at 24.5 s; hence 32 s.
# `step_adjust` off (the ankle-only limit), set on with --set.
drives: dc_motor
name: push_limit_walk_drives
description: walk_drives (on the drives, 12 steps) to 32 s, one 0.2 s push on the trunk in steps 6-7
model: model/scene.xml
duration: 32.0
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      steps: 12
      step_length: 0.2
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 1.272792
      double_support_time: 0.424264
      turn_deg: 0
      start_hold: 0.3
      start_time: 1.0
      stop_time: 0.8
      pelvis_drop: 0.03
      com_shift: 1.0
      com_profile: hermite2
      knee_min_deg: 15
      swing_lift_fraction: 0.05
      land_depth: 0.0
    # the searched timing as it is: the walk's drive plan, with its 0.8 margin,
    # would stretch it to about 7 x (docs/WALKING.md "Walking within the drives")
    drive_plan:
      enabled: false
    gains:
      screw_kp: 8.0e5
      screw_kd: 6.0e4
      leg_kp: 6000
      leg_kd: 300
      feedforward: 1.0
    landing:
      force_gain: 2.0e-4
      relax_time: 0.3
      limit: 0.01
      replan: true
    balance:
      enabled: true
      capture_gain: 1.0
      ankle_share: 0.7
      ankle_pitch: true
      double_support: true
      com_kp: 2.4
      com_kd: 0.7
      zmp_margin: 0.02
      roll_kp: 0.5
      waist_limit_deg: 6
    step_adjust:
      enabled: false
disturbances:
  - type: push
    body: trunk
    impulse: [0, 0, 0]
    start: 7.7
    duration: 0.2
# a round of push_limit.py is 40 runs: no model.mjb (2 MB a run); add
# --set outputs.log_period=0.05 to shrink each log.csv from 28 MB to 3 MB
outputs:
  log_period: 0.005
  model_mjb: false
fall:
  pelvis_min_height: 0.6
