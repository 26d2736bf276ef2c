# drives: ideal -- measured at 4b9cfb0 (docs/DRIVES.md): with dc_motor it fell at 6.04 s (pelvis below 0.6 m); first drive limit left_thigh current at 0.469 s, first at the voltage limit right_knee at 2.549 s.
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
name: rough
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
