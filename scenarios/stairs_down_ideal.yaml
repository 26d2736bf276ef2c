# drives: ideal -- the ideal-drive comparison variant of stairs_down.yaml; on KUBIR's drives see stairs_down.yaml. Before the split this file was stairs_down.yaml; measured at 1f1cf1a with drives: dc_motor (KUBIR's own; docs/WALKING.md "Walking within the drives"): no time scale up to 8 fits its drives (drive_plan.feasible false; walked at 8 x), and in the shipped 28 s it covers 0.02 m (ideal 1.61 m); so its goal needs ideal drives. KUBIR's fastest sustained walk on its drives is walk_drives.yaml (docs/CAPABILITIES.md).
drives: ideal
# Stairs down (issue 14): from a landing at 0.75 m, 5 steps of 0.15 m
# rise and 0.30 m run down to the floor, step-to (the right foot leads, the
# left joins it on every tread; 0.8 + 1.6 s per step, the pelvis 6 cm
# lower than on the flat, as stairs_up), walk_forward's gait and stabilizer;
# the robot starts standing on the landing. Each leading foot takes the
# pelvis down to its lower tread in its own swing
# (terrain.step_down_share: 1): with the pelvis held at the stance's level
# the leg did not reach the tread below, the leg IK's nearest pose pulled
# the foot back and its heel face hung on the edge above (538 samples).
# The landing control may move the legs' lengths apart by 2 cm
# (landing.limit; the flat walk's 1 cm left the leading foot 5-8 mm above
# its tread while the COM moved over it, and the robot fell). It meets the
# issue's criterion (docs/TERRAIN.md).
name: stairs_down_ideal
description: 5 stairs of 0.15 m down, step-to, cubic gait
model: model/scene.xml
duration: 28.0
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
