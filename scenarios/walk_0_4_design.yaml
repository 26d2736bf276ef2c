# What KUBIR needs for 0.4 m/s (issue 28, docs/CAPABILITIES.md "What KUBIR
# needs for 0.4 m/s"): walk_fast's ZMP-preview gait, 0.25 m steps at 1.09 x
# its step times (0.654 s a step), on drives redesigned from the catalogue
# (model/motors.csv; sources model/README.md "Drives"), chosen with
# scripts/drive_demand.py from the same gait on ideal drives:
# - the six leg-pitch screws: maxon RE 50 200 W 24 V (578296) at a 48 V
#   supply (the ADS 50/5 amplifier's range ends at 50 V), current limit
#   42.1 A (4 x its 405 mN m / kM), GP 32 4.8:1 gearhead, 6 mm lead;
# - the waist roll: RE 40 24 V (148867, the knee's motor) at 24 V, 23.4 A.
# The rest is KUBIR's. Added motor mass (reported, not on the links): 2 x
# (1100 - 340) g thighs + 4 x (1100 - 480) g knees and ankles + 2 x
# (480 - 340) g waist roll = 4.28 kg.
# Measured at ca5ebb3 + branch answer28 (8 steps, this file): no fall, cruise
# 0.403 m/s, no drive at its voltage line, the thighs at their current limit
# 2.4 % of the steps; but the model ZMP >= 1 cm inside for 0.964 of the
# planned single support (< 0.98): the capability walk criterion is missed.
# 10 minutes (917 steps, `capability.py thermal --base THIS --length 0.25
# --scale 1 --minutes 10`): no fall, 241 m, cruise 0.402 m/s, no winding at
# its maximum (thighs 97.6 C peak of 125 C; at it after 17.7 min
# extrapolated), ZMP 0.969. As built (no overrides) this gait falls at
# 3.89 s; on ideal drives it walks 0.432 m/s, ZMP 0.999.
drives: dc_motor
drive_overrides:
  screw: {motor: RE50_578296, supply_voltage: 48, current_limit: 42.1, gearhead: 4.8, screw_lead: 0.006}
  waist_roll: {motor: RE40_148867, supply_voltage: 24, current_limit: 23.4}
name: walk_0_4_design
description: walk_fast's gait on a redesigned KUBIR (RE 50 24 V leg-pitch motors at 48 V, 4.8:1 gearheads, 6 mm leads, RE 40 waist roll), 8 steps of 0.25 m at 1.09 x walk_fast's step times (0.4905 s single, 0.1635 s double support)
model: model/scene.xml
duration: 10.986
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      steps: 8
      step_length: 0.25
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 0.4905
      double_support_time: 0.1635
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
    # the walk's drive plan off: the timing is the design's target, as in
    # docs/CAPABILITIES.md's searches (with it on, the walk would stretch it)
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
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
