# On KUBIR's drives (dc_motor; issue 28): walk_forward_ideal's walk, 10 steps of
# 0.2 m and a closing step, statically stable, with the balance loop on; the
# walk's drive plan (on by default, docs/WALKING.md "Walking within the drives")
# stretches its step times 5.315 x (0.5 + 1.2 s -> 2.66 + 6.38 s), the
# duration the whole stretched plan. Measured (ca5ebb3's code): no fall, 2.06 m,
# cruise 0.023 m/s, ZMP inside 1.000 of the planned single support; ideal
# (walk_forward_ideal.yaml, 24 s): 2.04 m, 0.118 m/s, 1.000.
drives: dc_motor
name: walk_forward
description: on the drives - 10 steps forward (0.2 m), cubic gait with ZMP balance control, stretched by the drive plan
model: model/scene.xml
duration: 127.3
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      steps: 10
      step_length: 0.2
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 0.5
      double_support_time: 1.2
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
