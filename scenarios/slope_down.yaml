# On KUBIR's drives (dc_motor): the steepest slope down measured on the
# drives (docs/CAPABILITIES.md): 2 deg over 2 m, at 2 x slope_down_ideal's
# step times (1.6 + 2.4 s), the drive plan off as in the measurement (2.9
# deg fell). Measured (ca5ebb3's code): no fall, the soles 0.069 m down
# (planned 0.070), 2.79 m; ideal (slope_down_ideal.yaml: 15 deg, 33 s):
# 0.536 m down.
drives: dc_motor
name: slope_down
description: on the drives - 2 degree slope down over 2 m, 0.2 m steps, cubic gait at 2 x its step times
model: model/scene.xml
duration: 66.0
initial:
  keyframe: stand
terrain:
  - {type: slope, angle_deg: -2, start: 0.55, length: 2.0, landing: 1.0, width: 1.6}
seed: 1
controller:
  name: walk
  params:
    gait:
      footsteps:
        - {side: right, x: 0.200, y: -0.10}
        - {side: left, x: 0.380, y: 0.10}
        - {side: right, x: 0.640, y: -0.10}
        - {side: left, x: 0.840, y: 0.10}
        - {side: right, x: 1.040, y: -0.10}
        - {side: left, x: 1.240, y: 0.10}
        - {side: right, x: 1.440, y: -0.10}
        - {side: left, x: 1.640, y: 0.10}
        - {side: right, x: 1.840, y: -0.10}
        - {side: left, x: 2.040, y: 0.10}
        - {side: right, x: 2.240, y: -0.10}
        - {side: left, x: 2.380, y: 0.10}
        - {side: right, x: 2.640, y: -0.10}
        - {side: left, x: 2.840, y: 0.10}
        - {side: right, x: 2.840, y: -0.10}
      swing_height: 0.04
      single_support_time: 1.6
      double_support_time: 2.4
      start_hold: 0.3
      start_time: 1.0
      stop_time: 0.8
      pelvis_drop: 0.03
      com_shift: 1.0
      com_profile: hermite2
      knee_min_deg: 15
      swing_lift_fraction: 0.05
      land_depth: 0.0
    terrain:
      clearance: 0.05
      lift_fraction: 0.35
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
model_overrides:
  noslip_iterations: 20
