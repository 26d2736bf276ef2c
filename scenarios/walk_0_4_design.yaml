# What KUBIR needs for 0.4 m/s (issue 28; docs/CAPABILITIES.md "What KUBIR
# needs for 0.4 m/s", which has the commands): the smallest change found.
# walk_fast's ZMP-preview gait, 8 steps of 0.25 m at 0.467 s single + 0.175 s
# double support (0.642 s a step; walk_fast's 0.45 + 0.15 s), the walk's
# drive plan off, on KUBIR's drives (dc_motor) with these changed, every
# motor from the catalogue (model/motors.csv; sources: model/README.md
# "Drives"):
# - thighs and knees: maxon RE 50 200 W 24 V (578296) in place of the RE 35
#   15 V and the RE 40 24 V, current limit 42.1 A (4 x its 405 mN m / kM, the
#   model's rule); thighs at 48 V with a 4.8:1 GP 32 gearhead and a 6 mm
#   lead; knees at 46.69 V with a 3.7:1 gearhead and a 5.593 mm lead
#   (scenarios/optimize/walk_0_4.yaml's pick); the supplies inside the ADS
#   50/5 amplifier's 12-50 V;
# - ankle pitch: KUBIR's RE 40 24 V (24 A) at 48 V, 3.7:1, 6 mm lead;
# - waist roll: RE 40 24 V (148867) at 24 V, 23.4 A, in place of the RE 35.
# Added motor mass (reported, not on the links): 2 x 760 g (thighs) +
# 2 x 620 g (knees) + 2 x 140 g (waist roll) = 3.04 kg.
# Measured at ca5ebb3 + branch answer28 (gcc RelWithDebInfo):
# - this file: sustained (scripts/capability.py's criterion): no fall,
#   2.11 m, cruise 0.408 m/s, model ZMP >= 1 cm inside for 0.985 of the
#   planned single support, no drive at its voltage line;
# - 10 minutes (`capability.py thermal --base THIS --length 0.25 --scale 1
#   --minutes 10`): 935 steps, no fall, 249.6 m, cruise 0.416 m/s, no winding
#   at its maximum: thighs 96.1 C peak (RE 50: 125 C), knees 80.8 C, ankle
#   pitch 93.5 C (RE 40: 155 C), waist roll 64.9 C; the thighs would reach
#   125 C after 19.2 min (extrapolated). The 10-minute walk's ZMP figure is
#   0.966 (< 0.98): with RE 50 ankles as well (docs/CAPABILITIES.md) it is
#   0.992.
# The ZMP criterion is at its edge: small changes of the knees' or ankles'
# figures give 0.89-0.96 (docs/CAPABILITIES.md).
# At perf27d (docs/PERFORMANCE.md, the preview sum run by run): no fall, cruise
# 0.405 m/s, ZMP inside 0.986 (the 8-step run; the 10-minute walk not re-run).
drives: dc_motor
drive_overrides:
  thigh: {motor: RE50_578296, supply_voltage: 48, current_limit: 42.1, gearhead: 4.8, screw_lead: 0.006}
  knee: {motor: RE50_578296, supply_voltage: 46.693643794286814, current_limit: 42.1, gearhead: 3.7, screw_lead: 0.005593415127063189}
  ankle_pitch: {supply_voltage: 48, gearhead: 3.7, screw_lead: 0.006}
  waist_roll: {motor: RE40_148867, supply_voltage: 24, current_limit: 23.4}
name: walk_0_4_design
description: walk_fast's gait at 0.4 m/s on a redesigned KUBIR (RE 50 200 W 24 V on the thigh and knee screws - thighs 48 V, 4.8:1, 6 mm; knees 46.7 V, 3.7:1, 5.59 mm - its RE 40 ankle pitch at 48 V, 3.7:1, 6 mm, an RE 40 waist roll), 8 steps of 0.25 m at 0.467 s single and 0.175 s double support
model: model/scene.xml
duration: 14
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
      single_support_time: 0.4671405987931506
      double_support_time: 0.17456121305819078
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
  model_mjb: false
fall:
  pelvis_min_height: 0.6
