# drives: ideal -- measured at 4b9cfb0 (docs/DRIVES.md): with dc_motor this base completes its 8.2 s, but the shipped push_standing_* fell with dc_motor (5.2-6.0 s) and the push limits of docs/WALKING.md are measured with the ideal drives.
drives: ideal
# The base of the standing push-limit measurement (scripts/push_limit.py,
# docs/WALKING.md "Push recovery"): walk_preview's controller with no steps
# (`steps: 0`: one closing step in place, ends 2.9 s), standing from then on;
# one 0.2 s push on the trunk at 4.0 s, the impulse and its direction set by
# the script; `step_adjust` and `stand_step` off (the ankle-only limit),
# set on with --set. Recovered: no fall in the 4 s after the push.
name: push_limit_standing
description: walk_preview standing (no steps), one 0.2 s push on the trunk at 4 s
model: model/scene.xml
duration: 8.2
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      steps: 0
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
    # the walk's drive plan (docs/WALKING.md "Walking within the drives"): on, as
    # by default; push_limit.py's --set controller.params.drive_plan.enabled=false
    # measures the drives with the scenario's own timing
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
    step_adjust:
      enabled: false
      max_width: 0.45
    stand_step:
      enabled: false
      threshold: 0.02
      # step timing (docs/WALKING.md, "Step timing"): off at these defaults
      double_support_time: 0.1
      single_support_time: 0.5
      min_double_support_time: 0.1
      min_single_support_time: 0.5
      swing_height: 0.04
disturbances:
  - type: push
    body: trunk
    impulse: [40, 0, 0]
    start: 4.0
    duration: 0.2
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
