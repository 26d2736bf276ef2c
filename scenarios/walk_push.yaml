# On KUBIR's drives (dc_motor): walk_forward (its gait stretched 5.315 x by
# the drive plan) with a lateral push of 50 N along +y for 0.2 s (10 N s)
# on the trunk at 63.45 s, the middle of the 7th double support of the
# stretched walk (60.40-66.81 s measured): the smallest walking-push limit on
# the drives is 11 N s (ankle only, docs/CAPABILITIES.md). Measured
# (ca5ebb3's code): no fall, the walk to its end, 2.04 m, ZMP inside 1.000;
# ideal (walk_push_ideal.yaml): 60 N (12 N s) at 12.1 s, 2.04 m.
drives: dc_motor
name: walk_push
description: on the drives - walk_forward with a lateral push on the trunk mid-walk
model: model/scene.xml
duration: 127.3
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
disturbances:
  - type: push
    body: trunk
    force: [0, 50, 0]
    start: 63.45
    duration: 0.2
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
