# drives: ideal -- the ideal-drive comparison variant of slope_up.yaml; on KUBIR's drives see slope_up.yaml. Before the split this file was slope_up.yaml; measured at 1f1cf1a with drives: dc_motor (KUBIR's own; docs/WALKING.md "Walking within the drives"): no time scale up to 8 fits its drives (drive_plan.feasible false; walked at 8 x), and in the shipped 32 s it covers 0.17 m (ideal 2.85 m); so its goal needs ideal drives. KUBIR's fastest sustained walk on its drives is walk_drives.yaml (docs/CAPABILITIES.md).
drives: ideal
# Slope up (issue 14): 15 degrees over 2 m (0.54 m up), then a landing;
# 0.2 m steps (placed so that no sole lies across the slope's ends) with the soles turned onto the
# slope, the pelvis following the stance foot's ground. Met (docs/TERRAIN.md):
# no fall, the largest stance slip 4.3 mm. Three things make it: MuJoCo's
# noslip pass (model_overrides: the soft friction constraints let a sole
# creep 1.2-1.7 cm per stance at a force well inside the friction cone), and
# the landing replan with the footholds kept (terrain.keep_footholds: each
# landing fell 6 mm further short, 6 cm at the top, a heel on the ramp's edge),
# and, since issue 27 (the F/T sensors read one step old), landing.force_gain
# 1e-4: the flat walks' 2e-4 drove every ramp landing's 2.4-3.9 kN impact to
# the 1 cm limit within 20 ms, lifting the landed foot and rolling the pelvis
# (fell at 22.7 s; with 1e-4 it walks with F/T latency up to 5 steps, 5 N of
# noise, 500 Hz control, initial joint noise; docs/TERRAIN.md, "Slopes").
name: slope_up_ideal
description: 15 degree slope up over 2 m, 0.2 m steps, cubic gait
model: model/scene.xml
duration: 32.0
initial:
  keyframe: stand
terrain:
  - {type: slope, angle_deg: 15, start: 0.55, length: 2.0, landing: 1.5, width: 1.6}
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
      keep_footholds: true
    gains:
      screw_kp: 8.0e5
      screw_kd: 6.0e4
      leg_kp: 6000
      leg_kd: 300
      feedforward: 1.0
    landing:
      force_gain: 1.0e-4
      relax_time: 0.3
      replan: true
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
