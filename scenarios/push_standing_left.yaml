# Standing push recovery by stepping (issue 13; docs/WALKING.md, "Push
# recovery"): walk_preview's controller standing (no planned steps; one
# closing step in place ends by 2.9 s), a 0.2 s push of 48 N s sideways
# (+y, to the left) on the trunk at 4.0 s. The ankle alone recovers 46 N s
# sideways (both feet down) and this push tips the robot over with stepping
# off; stand_step steps the pushed foot out and closes the other. 48 N s
# is the largest sideways push stepping recovers: 1.04 x the ankle's, not
# the issue's 1.5 x (69 N s): to lift the loaded foot the ZMP must go under
# the other foot first, and the capture point then runs past the farthest
# landing (docs/WALKING.md, "Sideways").
name: push_standing_left
description: standing, 48 N s push to the left on the trunk at 4 s, recovered by stepping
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
    stand_step:
      enabled: true
disturbances:
  - type: push
    body: trunk
    impulse: [0, 48, 0]
    start: 4.0
    duration: 0.2
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
