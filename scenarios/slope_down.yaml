# Slope down (issue 14): from a landing at 0.54 m, 15 degrees down over
# 2 m to the floor; walk_forward's 0.2 m steps with the soles turned onto
# the slope; the robot starts standing on the landing. With MuJoCo's noslip
# pass (model_overrides; docs/TERRAIN.md) it walks down without a fall, but
# the largest stance slip is 14.2 mm (a landing at the ramp's foot; 7-9 mm
# on the ramp's landings): the 1 cm bound is NOT met (10 deg meets it).
name: slope_down
description: 15 degree slope down over 2 m, 0.2 m steps, cubic gait
model: model/scene.xml
duration: 32.0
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
      lift_fraction: 0.25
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
