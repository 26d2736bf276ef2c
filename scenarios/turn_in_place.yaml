# On KUBIR's drives (dc_motor): turn_in_place_ideal's 180 deg turn on the spot
# in 18 steps of 15 deg; the drive plan stretches its step times 1.913 x
# (0.7 + 1.2 s -> 1.34 + 2.30 s), the duration the whole stretched plan.
# Measured (ca5ebb3's code): no fall, the soles turned 205.5 deg (planned
# 180.8), 0.05 m off the spot, ZMP inside 1.000; ideal
# (turn_in_place_ideal.yaml, 40 s): 181.0 deg, 0.02 m.
drives: dc_motor
name: turn_in_place
description: on the drives - turn in place by 180 deg, 18 steps through the waist yaw joints, stretched by the drive plan
model: model/scene.xml
duration: 78.7
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      steps: 18
      step_length: 0.0
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 0.7
      double_support_time: 1.2
      turn_deg: 15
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
