# On KUBIR's drives (dc_motor): standing (walk_preview's controller, no
# planned steps; the closing step in place ends by 2.9 s), a 0.2 s push of
# 45 N s forward (+x) on the trunk at 4.0 s, recovered with step_adjust and
# stand_step on, the drive plan off as in the measurement (with it on the
# closing step is stretched, and a recovery step is taken at 8 x: every
# push tried fell). The push lies within the standing limits measured on the
# drives (docs/CAPABILITIES.md): 41 N s ankle only, 50 N s with
# stepping. Measured (ca5ebb3's code): no fall; the ankle alone falls at 5.89 s.
# Ideal (push_standing_forward_ideal.yaml): 60 N s, recovered by stepping.
drives: dc_motor
name: push_standing_forward
description: on the drives - standing, 45 N s forward push on the trunk at 4 s, recovered by stepping
model: model/scene.xml
duration: 8.0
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
    # the drive plan off, as in the measurement (docs/CAPABILITIES.md; the
    # header says why): the timing as written is what the drives follow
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
    step_adjust:
      enabled: true
      max_width: 0.6
    stand_step:
      enabled: true
      min_double_support_time: 0.05
      min_single_support_time: 0.25
      swing_height: 0.10
disturbances:
  - type: push
    body: trunk
    impulse: [45, 0, 0]
    start: 4.0
    duration: 0.2
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
