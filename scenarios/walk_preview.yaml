# On KUBIR's drives (dc_motor): walk_preview_ideal's walk, 20 steps of 0.25 m
# by ZMP preview control with the footsteps replanned from each landing; the
# drive plan stretches its step times 4.855 x (0.65 + 0.15 s -> 3.16 +
# 0.73 s), the duration the whole stretched plan. Measured (ca5ebb3's code):
# no fall, 4.69 m, cruise 0.059 m/s, ZMP inside 0.985; ideal
# (walk_preview_ideal.yaml, 21 s): 5.43 m, 0.338 m/s, 0.995.
# At perf27d (docs/PERFORMANCE.md, the preview sum run by run): no fall, 4.73
# m, cruise 0.060 m/s, ZMP inside 0.986.
drives: dc_motor
name: walk_preview
description: on the drives - 20 steps of 0.25 m, ZMP preview control, stretched by the drive plan
model: model/scene.xml
duration: 105.2
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      steps: 20
      step_length: 0.25
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 0.65
      double_support_time: 0.15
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
