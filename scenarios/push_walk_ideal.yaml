# drives: ideal -- the ideal-drive comparison variant of push_walk.yaml; on KUBIR's drives see push_walk.yaml. Before the split this file was push_walk.yaml; measured at 1f1cf1a with drives: dc_motor (KUBIR's own; docs/WALKING.md "Walking within the drives"): its drive plan stretches the step times 4.86 x, and it falls at 10.50 s (pelvis below 0.6 m); on ideal drives it completes; so its goal needs ideal drives. KUBIR's fastest sustained walk on its drives is walk_drives.yaml (docs/CAPABILITIES.md).
drives: ideal
# Walking push (issue 13; docs/WALKING.md, "Push recovery"): walk_preview
# (20 x 0.25 m, 0.15 + 0.65 s per step) with step adjustment on, and a
# 30 N s push along -y on the trunk at 8.1-8.3 s: mid single support of step
# 8, the right foot swinging, so the push is towards the swing side. Step
# adjustment moves the right foot's landing out and, at its touchdown,
# re-bases the reference on the measured state (step_adjust.rebase): the
# walk goes on to the end. With step_adjust off it falls at 12.84 s, with
# rebase off at 11.77 s (tests/walk_push_recovery_test.cc).
name: push_walk_ideal
description: walk_preview, 30 N s sideways push towards the swing side mid single support, step adjustment on
model: model/scene.xml
duration: 21.0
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
    impulse: [0, -30, 0]
    start: 8.1
    duration: 0.2
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
