# drives: ideal -- the ideal-drive comparison variant of turn_in_place.yaml; on KUBIR's drives see turn_in_place.yaml. Before the split this file was turn_in_place.yaml; measured at 1f1cf1a with drives: dc_motor (KUBIR's own; docs/WALKING.md "Walking within the drives"): its drive plan stretches the step times 1.91 x, and in the shipped 40 s it covers -0.05 m (ideal -0.02 m), turns 114 deg (ideal 181 deg); so its goal needs ideal drives. KUBIR's fastest sustained walk on its drives is walk_drives.yaml (docs/CAPABILITIES.md).
drives: ideal
# Turn in place: 18 steps of 0 m with turn_deg 15 (each footprint 15 deg past
# the heading midway between the feet, so the heading grows by 10 deg a step),
# then a closing step: 180.8 deg planned; otherwise walk_forward's gait and
# gains. docs/WALKING.md has the heading reached.
name: turn_in_place_ideal
description: turn in place by 180 deg, 18 steps through the waist yaw joints
model: model/scene.xml
duration: 40.0
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      steps: 18
      step_length: 0.0
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 0.7
      double_support_time: 1.2
      turn_deg: 15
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
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
