# On KUBIR's drives (dc_motor): walk_preview (stretched 4.855 x by the drive
# plan) with step adjustment on, and a 15 N s push along -y on the trunk at
# 38.55-38.75 s: 56 % into step 8's single support of the stretched walk
# (36.96-39.92 s measured), the right foot swinging, so towards the swing
# side, within the walking-push limit on the drives with stepping (17 N s,
# docs/CAPABILITIES.md). Measured (ca5ebb3's code): no fall, the walk to its
# end (3.64 m: the 12 adjusted steps each cut to the drives' bound), ZMP
# inside 0.974; ideal (push_walk_ideal.yaml): 30 N s at 8.1 s, 5.46 m.
# At perf27d (docs/PERFORMANCE.md, the preview sum run by run): no fall, the
# walk to its end, 4.12 m, ZMP inside 0.977.
drives: dc_motor
name: push_walk
description: on the drives - walk_preview stretched by the drive plan, 15 N s sideways push towards the swing side mid single support, step adjustment on
model: model/scene.xml
duration: 105.2
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      steps: 20
      step_length: 0.25
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 0.65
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
    step_adjust:
      enabled: true
disturbances:
  - type: push
    body: trunk
    impulse: [0, -15, 0]
    start: 38.55
    duration: 0.2
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
