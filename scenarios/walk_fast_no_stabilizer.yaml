# On KUBIR's drives (dc_motor): walk_fast with the stabilizer off
# (balance.enabled: false), stretched 7.144 x by the drive plan as walk_fast:
# it misses the ZMP criterion. Measured (ca5ebb3's code): no fall, 4.40 m,
# ZMP inside 0.523 (< 0.98); ideal (walk_fast_no_stabilizer_ideal.yaml):
# 5.33 m, 0.834.
# At perf27d (docs/PERFORMANCE.md, the preview sum run by run): no fall, 4.08
# m, ZMP inside 0.601.
drives: dc_motor
name: walk_fast_no_stabilizer
description: on the drives - walk_fast with the stabilizer off (balance.enabled false)
model: model/scene.xml
duration: 109.6
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      steps: 18
      step_length: 0.25
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 0.45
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
      enabled: false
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
