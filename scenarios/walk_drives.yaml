# KUBIR's fastest sustained walk within its drives (issue 28, the main job):
# walk_fast's ZMP-preview gait on the robot's drives (dc_motor, the default),
# 0.2 m steps, its step times stretched 2.83 x: the fastest sustained pace
# `scripts/capability.py walk --base walk_fast --lengths 0.2 --scales 1:4`
# found at bd94455 (0.110 m/s cruise; the next faster, 2.71 x, misses the ZMP
# criterion: docs/CAPABILITIES.md). walk_drives_ideal is the same walk on
# ideal torque sources, for comparison.
# At perf27d (docs/PERFORMANCE.md, the preview sum run by run): 0.107 m/s
# cruise at this pace, ZMP inside 0.986; the lead study re-run there finds the
# same pace, 2.83 x.
drives: dc_motor
name: walk_drives
description: KUBIR as built, on its drives - walk_fast's gait at its fastest sustained pace, 8 steps of 0.2 m at 2.83 x its step times (1.27 s single, 0.42 s double support)
model: model/scene.xml
duration: 20.374
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      steps: 8
      step_length: 0.2
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 1.272792
      double_support_time: 0.424264
      turn_deg: 0
      start_hold: 0.3
      start_time: 1.0
      stop_time: 0.8
      pelvis_drop: 0.03
      com_shift: 1.0
      com_profile: hermite2
      knee_min_deg: 15
      swing_lift_fraction: 0.05
      land_depth: 0.0
    # the searched timing as it is: the walk's drive plan, with its 0.8 margin,
    # would stretch it to about 7 x (docs/WALKING.md "Walking within the drives")
    drive_plan:
      enabled: false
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
