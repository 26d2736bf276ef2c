# drives: ideal -- the ideal-drive comparison variant of push_standing_right.yaml; on KUBIR's drives see push_standing_right.yaml. Before the split this file was push_standing_right.yaml; measured at 1f1cf1a with drives: dc_motor (KUBIR's own; docs/WALKING.md "Walking within the drives"): its drive plan stretches the step times 1.97 x, and it falls at 5.92 s (pelvis below 0.6 m); on ideal drives it completes; so its goal needs ideal drives. KUBIR's fastest sustained walk on its drives is walk_drives.yaml (docs/CAPABILITIES.md).
drives: ideal
# Standing push recovery by stepping (issue 13; docs/WALKING.md, "Push
# recovery"): walk_preview's controller standing (no planned steps; one
# closing step in place ends by 2.9 s), a 0.2 s push of 69 N s sideways
# (-y, to the right) on the trunk at 4.0 s: 1.5 x the 46 N s the ankle alone
# recovers (both feet down); with stepping off it tips the robot over.
# stand_step steps the pushed foot out, wide (step_adjust.max_width 0.6
# m), the soles lifted 0.10 m, and closes the other, as many times as the
# capture point asks (five steps here, about 1 m sideways; standing by
# 12 s); the step timing shortens the double support (to 0.05 s) and the
# swing (to 0.25 s) when the capture point would run past the landing's
# reach (docs/WALKING.md, "Step timing", "Sideways": the pushes between
# 46 and 72 N s, recovered and not).
name: push_standing_right_ideal
description: standing, 69 N s push to the right on the trunk at 4 s, recovered by stepping
model: model/scene.xml
duration: 12.0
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
      max_width: 0.6
    stand_step:
      enabled: true
      min_double_support_time: 0.05
      min_single_support_time: 0.25
      swing_height: 0.10
disturbances:
  - type: push
    body: trunk
    impulse: [0, -69, 0]
    start: 4.0
    duration: 0.2
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
