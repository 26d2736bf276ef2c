# drives: ideal -- measured at 4b9cfb0 (docs/DRIVES.md): with dc_motor it fell at 8.87 s (pelvis below 0.6 m); first drive limit left_thigh current at 0.492 s.
drives: ideal
# The base of the walking push-limit measurement (scripts/push_limit.py,
# docs/WALKING.md "Push recovery"): walk_preview (0.25 m steps, 0.15 s
# double + 0.65 s single support), one 0.2 s push on the trunk in the stride
# of steps 8 and 9 (planned 7.7-9.3 s: step 8 swings the right foot from
# 7.85 s, step 9 the left from 8.65 s); the script sets the start (10
# phases, every 0.16 s from 7.7 s) and the impulse. Recovered: no fall by
# 14.5 s (at least 5 s after the push). `step_adjust` off (the ankle-only
# limit), set on with --set.
name: push_limit_walk
description: walk_preview to 14.5 s, one 0.2 s push on the trunk in steps 8-9
model: model/scene.xml
duration: 14.5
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
disturbances:
  - type: push
    body: trunk
    impulse: [40, 0, 0]
    start: 7.7
    duration: 0.2
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
