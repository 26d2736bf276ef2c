# On KUBIR's drives (dc_motor): the highest stair measured on the drives
# (docs/CAPABILITIES.md): 5 stairs of 0.08125 m up, step-to, at 2 x
# stairs_up_ideal's step times (1.6 + 3.2 s), the drive plan off as in the
# measurement (0.09 m fell). Measured (ca5ebb3's code): no fall, the soles
# 0.406 m up (planned 0.406), 1.41 m; ideal (stairs_up_ideal.yaml: 0.15 m
# stairs, 28 s): 0.750 m up.
drives: dc_motor
name: stairs_up
description: on the drives - 5 stairs of 0.08125 m up, step-to, cubic gait at 2 x its step times
model: model/scene.xml
duration: 56.0
initial:
  keyframe: stand
terrain:
  - {type: stairs, start: 0.2, rise: 0.08125, run: 0.30, count: 5, landing: 1.0, width: 1.6}
seed: 1
controller:
  name: walk
  params:
    gait:
      footsteps:
        - {side: right, x: 0.310, y: -0.10}
        - {side: left, x: 0.310, y: 0.10}
        - {side: right, x: 0.610, y: -0.10}
        - {side: left, x: 0.610, y: 0.10}
        - {side: right, x: 0.910, y: -0.10}
        - {side: left, x: 0.910, y: 0.10}
        - {side: right, x: 1.210, y: -0.10}
        - {side: left, x: 1.210, y: 0.10}
        - {side: right, x: 1.510, y: -0.10}
        - {side: left, x: 1.510, y: 0.10}
      swing_height: 0.04
      single_support_time: 1.6
      double_support_time: 3.2
      start_hold: 0.3
      start_time: 1.0
      stop_time: 0.8
      pelvis_drop: 0.06
      com_shift: 1.0
      com_profile: hermite2
      knee_min_deg: 15
      swing_lift_fraction: 0.05
      land_depth: 0.0
    terrain:
      clearance: 0.05
      lift_fraction: 0.25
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
