# drives: ideal -- the ideal-drive comparison variant of walk_no_balance.yaml; on KUBIR's drives see walk_no_balance.yaml. Before the split this file was walk_no_balance.yaml; measured at 1f1cf1a with drives: dc_motor (KUBIR's own; docs/WALKING.md "Walking within the drives"): its drive plan stretches the step times 5.32 x, and in the shipped 24 s it covers 0.23 m (ideal 2.04 m); so its goal needs ideal drives. KUBIR's fastest sustained walk on its drives is walk_drives.yaml (docs/CAPABILITIES.md).
drives: ideal
# walk_forward with the balance loop OFF (balance.enabled: false), to compare:
# the same gait, gains and landing control. docs/WALKING.md has both runs.
name: walk_no_balance_ideal
description: walk_forward with the balance loop off (comparison)
model: model/scene.xml
duration: 24.0
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      steps: 10
      step_length: 0.2
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 0.5
      double_support_time: 1.2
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
      enabled: false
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
