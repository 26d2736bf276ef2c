# drives: ideal -- the ideal-drive comparison variant of slope_down.yaml; on KUBIR's drives see slope_down.yaml. Before the split this file was slope_down.yaml; measured at 1f1cf1a with drives: dc_motor (KUBIR's own; docs/WALKING.md "Walking within the drives"): no time scale up to 8 fits its drives (drive_plan.feasible false; walked at 8 x), and in the shipped 33 s it covers 0.21 m (ideal 2.88 m); so its goal needs ideal drives. KUBIR's fastest sustained walk on its drives is walk_drives.yaml (docs/CAPABILITIES.md).
drives: ideal
# Slope down (issue 14): from a landing at 0.54 m, 15 degrees down over
# 2 m to the floor; walk_forward's 0.2 m steps with the soles turned onto
# the slope; the robot starts standing on the landing. With MuJoCo's noslip
# pass (model_overrides; docs/TERRAIN.md) and the swing's descent over 35 %
# of the swing (terrain.lift_fraction; the sole comes down at up to 1.3 m/s
# instead of 1.8, the knee overshoots its 15 deg minimum to -5.7 deg instead
# of -11) it walks down without a fall, the largest stance slip 6.1 mm
# (14.2 mm with 0.25). The touchdowns wait for the lower foot (0.7 s in
# all): 33 s lets the stop end.
name: slope_down_ideal
description: 15 degree slope down over 2 m, 0.2 m steps, cubic gait, slow descent of the swing
model: model/scene.xml
duration: 33.0
initial:
  keyframe: stand
terrain:
  - {type: slope, angle_deg: -15, start: 0.55, length: 2.0, landing: 1.0, width: 1.6}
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
      single_support_time: 0.80
      double_support_time: 1.20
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
