# drives: ideal -- the ideal-drive comparison variant of stairs_up.yaml; on KUBIR's drives see stairs_up.yaml. Before the split this file was stairs_up.yaml; measured at 1f1cf1a with drives: dc_motor (KUBIR's own; docs/WALKING.md "Walking within the drives"): no time scale up to 8 fits its drives (drive_plan.feasible false; walked at 8 x), and in the shipped 28 s it covers 0.02 m (ideal 1.54 m); so its goal needs ideal drives. KUBIR's fastest sustained walk on its drives is walk_drives.yaml (docs/CAPABILITIES.md).
drives: ideal
# Stairs up (issue 14): 5 steps of 0.15 m rise and 0.30 m run, then a
# landing, climbed step-to (both feet on every tread: the right foot leads,
# the left joins it; 1.6 s double supports, the pelvis 6 cm lower than on
# the flat for the trailing leg's reach),
# walk_forward's static gait and stabilizer. The walk
# controller knows the terrain from the model's terrain_* geoms
# (controllers/walk/terrain_steps.h): footholds, pelvis level, swing apex
# 5 cm above the step edge. docs/TERRAIN.md has what it gives.
name: stairs_up_ideal
description: 5 stairs of 0.15 m up, step-to, cubic gait
model: model/scene.xml
duration: 28.0
initial:
  keyframe: stand
terrain:
  - {type: stairs, start: 0.2, rise: 0.15, run: 0.30, count: 5, landing: 1.0, width: 1.6}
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
