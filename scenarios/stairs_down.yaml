# On KUBIR's drives (dc_motor): stairs_down_ideal's 5 stairs of 0.15 m down,
# step-to; no time scale up to 8 fits the drive plan's prediction
# (drive_plan.feasible false), so it walks at 8 x (0.8 + 1.6 s -> 6.4 +
# 12.8 s), the duration the whole plan. Measured (ca5ebb3's code): no fall,
# the soles 0.749 m down (planned 0.75), ZMP inside 1.000. At 1 x and 2 x
# its times even 0.02 m stairs fell (docs/CAPABILITIES.md); ideal
# (stairs_down_ideal.yaml, 28 s): 0.750 m down.
drives: dc_motor
name: stairs_down
description: on the drives - 5 stairs of 0.15 m down, step-to, cubic gait at 8 x its step times
model: model/scene.xml
duration: 226.0
initial:
  keyframe: stand
terrain:
  - {type: stairs, up: false, start: 0.25, rise: 0.15, run: 0.30, count: 5, landing: 1.0, width: 1.6}
seed: 1
controller:
  name: walk
  params:
    gait:
      footsteps:
        - {side: right, x: 0.360, y: -0.10}
        - {side: left, x: 0.360, y: 0.10}
        - {side: right, x: 0.660, y: -0.10}
        - {side: left, x: 0.660, y: 0.10}
        - {side: right, x: 0.960, y: -0.10}
        - {side: left, x: 0.960, y: 0.10}
        - {side: right, x: 1.260, y: -0.10}
        - {side: left, x: 1.260, y: 0.10}
        - {side: right, x: 1.560, y: -0.10}
        - {side: left, x: 1.560, y: 0.10}
      swing_height: 0.04
      single_support_time: 0.80
      double_support_time: 1.60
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
      step_down_share: 1.0
    gains:
      screw_kp: 8.0e5
      screw_kd: 6.0e4
      leg_kp: 6000
      leg_kd: 300
      feedforward: 1.0
    landing:
      force_gain: 2.0e-4
      relax_time: 0.3
      limit: 0.02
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
