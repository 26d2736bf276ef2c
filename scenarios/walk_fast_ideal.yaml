# drives: ideal -- the ideal-drive comparison variant of walk_fast.yaml; on KUBIR's drives see walk_fast.yaml. Before the split this file was walk_fast.yaml; measured at 1f1cf1a with drives: dc_motor (KUBIR's own; docs/WALKING.md "Walking within the drives"): its drive plan stretches the step times 7.14 x, and in the shipped 15 s it covers 0.26 m (ideal 5.26 m); so its goal needs ideal drives. KUBIR's fastest sustained walk on its drives is walk_drives.yaml (docs/CAPABILITIES.md).
drives: ideal
# Fast dynamic walk (issue 11: >= 0.4 m/s over >= 4 m): walk_preview with
# 18 steps of 0.25 m at 0.6 s per step, 0.45 s single and 0.15 s double
# support (0.42 m/s planned; the feet land long, so about 0.46 m/s). The
# issue's example split, 0.5 s + 0.1 s, misses the ZMP criterion
# (docs/WALKING.md). No motor limit changed.
name: walk_fast_ideal
description: 18 steps of 0.25 m at 0.6 s per step (0.45 s single, 0.15 s double support), ZMP preview control
model: model/scene.xml
duration: 15.0
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      steps: 18
      step_length: 0.25
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 0.45
      double_support_time: 0.15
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
    # the walk's drive plan (docs/WALKING.md "Walking within the drives"): on,
    # as by default; it does nothing on `drives: ideal` (this file's), and on
    # the robot's drives it stretches the step times to what they can follow
    drive_plan:
      enabled: true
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
