# On KUBIR's drives (dc_motor): KUBIR's fastest sustained walk, walk_drives.yaml's
# gait and pace (docs/CAPABILITIES.md): walk_fast's preview gait, 8 steps of
# 0.2 m at 2.83 x its step times (1.27 + 0.42 s), the drive plan off (the
# searched timing as it is). Measured (ca5ebb3's code): no fall, 1.52 m,
# cruise 0.110 m/s, ZMP inside 0.980 (18 steps at this pace: 0.979, short of
# the criterion); ideal (walk_fastest_ideal.yaml: 18 steps of 0.3 m at 0.5
# s): 6.58 m, 0.677 m/s, 0.991.
# At perf27d (docs/PERFORMANCE.md, the preview sum run by run): no fall, 1.52
# m, cruise 0.107 m/s, ZMP inside 0.986.
drives: dc_motor
name: walk_fastest
description: on the drives - KUBIR's fastest sustained walk, 8 steps of 0.2 m at 2.83 x walk_fast's step times (1.27 s single, 0.42 s double support)
model: model/scene.xml
duration: 20.374
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      steps: 8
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
    # the drive plan off, as in the measurement (docs/CAPABILITIES.md; the
    # header says why): the timing as written is what the drives follow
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
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
