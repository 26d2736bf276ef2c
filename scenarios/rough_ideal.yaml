# drives: ideal -- the ideal-drive comparison variant of rough.yaml; on KUBIR's drives see rough.yaml. Before the split this file was rough.yaml; measured at 1f1cf1a with drives: dc_motor (KUBIR's own; docs/WALKING.md "Walking within the drives"): no time scale up to 8 fits its drives (drive_plan.feasible false; walked at 8 x), and in the shipped 25 s it covers 0.02 m (ideal 3.18 m); so its goal needs ideal drives. KUBIR's fastest sustained walk on its drives is walk_drives.yaml (docs/CAPABILITIES.md).
drives: ideal
# Rough ground (issue 14): 0.3 m tiles with heights 3 cm +- 3 cm drawn
# from the seed (0 .. 6 cm above the floor) over 3 m; 0.3 m steps, each
# foot on a tile of its own (the feet at y = +-0.1 m, the tiles split at
# y = 0), the footholds' heights known. A foot that lands on a lower tile
# than its stance takes the pelvis down in its own swing
# (terrain.step_down_share: 1): with the pelvis held at the stance's level
# the leg did not reach a lower tile, the leg IK's nearest pose pulled the
# foot 2 cm back and its heel face struck the higher tile behind (15
# samples). docs/TERRAIN.md has the results.
name: rough_ideal
description: +-3 cm tiles over 3 m, 0.3 m steps, cubic gait
model: model/scene.xml
duration: 25.0
initial:
  keyframe: stand
terrain:
  - {type: rough, start: 0.35, length: 3.0, width: 0.6, tile: 0.3, height: 0.03}
seed: 1
controller:
  name: walk
  params:
    gait:
      footsteps:
        - {side: right, x: 0.460, y: -0.10}
        - {side: left, x: 0.760, y: 0.10}
        - {side: right, x: 1.060, y: -0.10}
        - {side: left, x: 1.360, y: 0.10}
        - {side: right, x: 1.660, y: -0.10}
        - {side: left, x: 1.960, y: 0.10}
        - {side: right, x: 2.260, y: -0.10}
        - {side: left, x: 2.560, y: 0.10}
        - {side: right, x: 2.860, y: -0.10}
        - {side: left, x: 3.160, y: 0.10}
        - {side: right, x: 3.160, y: -0.10}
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
