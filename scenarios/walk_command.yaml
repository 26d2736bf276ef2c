# On KUBIR's drives (dc_motor): walk_command_ideal's program on a velocity
# command (forward 2 m, stop, four side steps left, a 180 deg turn in place,
# back 2 m) at a pace its drives follow: every step time, the start and
# stop phases and the command times 5 x (t -> 0.3 + 5 (t - 0.3)), the
# commanded velocities / 5 (the same footsteps, 4 s a step). The drive plan
# finds it within the drives as it is (scale 1: a stretch would lengthen
# each commanded step; its peak use 0.60 of the 0.8 margin). Measured
# (ca5ebb3's code): no fall, turned 180.3 deg, ends 0.34 m from its start
# (3 walks from standing), ZMP inside 1.000; ideal (walk_command_ideal.yaml,
# 52 s): 180.0 deg, 0.19 m (4 walks).
# At perf27d (docs/PERFORMANCE.md, the preview sum run by run): no fall, turned
# 176.3 deg, ends 0.39 m from its start, ZMP inside 1.000.
drives: dc_motor
name: walk_command
description: on the drives - forward 2 m, stop, 4 side steps left, turn 180 deg, back 2 m on a velocity command, 4 s a step
model: model/scene.xml
duration: 258.8
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      command:
        - {t: 0, vx: 0.05}
        - {t: 39.8, vx: 0}
        - {t: 56.3, vy: 0.01}
        - {t: 72.3, vy: 0}
        - {t: 86.3, yaw_rate_deg: 1.875}
        - {t: 181.8, yaw_rate_deg: 0}
        - {t: 198.8, vx: 0.05}
        - {t: 238.8, vx: 0}
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 3.25
      double_support_time: 0.75
      start_hold: 0.3
      start_time: 5
      stop_time: 4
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
      replan: true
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
