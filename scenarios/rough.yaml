# On KUBIR's drives (dc_motor): rough ground that holds: tiles 3 cm +- 3 cm
# (0 .. 6 cm above the floor) over 3 m as in rough_ideal, but 0.6 m tiles
# (both feet on each) and 20 step-to steps of 0.3 m (the feet side by side
# on each half tile), the pelvis 6 cm lowered (stairs_up's gait); the drive
# plan stretches its step times 6.021 x (0.8 + 1.6 s -> 4.82 + 9.63 s).
# Measured (ca5ebb3's code): no fall, 3.03 m, ZMP inside 1.000; the soles'
# side faces touch a tile in 782 samples (first at 195.4 s), the largest
# stance slip 4.3 cm. Every variant of rough_ideal's own ground tried fell
# (0.3 m tiles, each foot on its own): its 0.3 m alternating steps at 2 x
# and 4.6 x (+-3, +-1 and 0 cm) and with the plan (8 x, +-1 cm); step-to at
# 2 x (+-3, +-1 cm) and with the plan (+-3 cm: 8 x, +-1 cm: 5.9 x); 0.6 m
# tiles at 2 x, plan off (+-3, +-2 cm). Ideal (rough_ideal.yaml: 0.3 m
# tiles, 11 steps of 0.3 m, 25 s): no fall, 3.18 m.
drives: dc_motor
name: rough
description: on the drives - +-3 cm tiles of 0.6 m over 3 m, 20 step-to steps of 0.3 m, cubic gait stretched by the drive plan
model: model/scene.xml
duration: 305.0
initial:
  keyframe: stand
terrain:
  - {type: rough, start: 0.2, length: 3.0, width: 0.6, tile: 0.6, height: 0.03}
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
        - {side: right, x: 1.810, y: -0.10}
        - {side: left, x: 1.810, y: 0.10}
        - {side: right, x: 2.110, y: -0.10}
        - {side: left, x: 2.110, y: 0.10}
        - {side: right, x: 2.410, y: -0.10}
        - {side: left, x: 2.410, y: 0.10}
        - {side: right, x: 2.710, y: -0.10}
        - {side: left, x: 2.710, y: 0.10}
        - {side: right, x: 3.010, y: -0.10}
        - {side: left, x: 3.010, y: 0.10}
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
