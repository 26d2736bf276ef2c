# kubir optimize (docs/OPTIMIZE.md): the six-motor variant of walk_0_4.yaml
# (docs/CAPABILITIES.md "What KUBIR needs for 0.4 m/s"): walk_0_4_design's
# motors fixed (RE 50 200 W 24 V thighs at 48 V, 4.8:1, 6 mm; RE 50 knees;
# KUBIR's RE 40 ankle pitch; RE 40 24 V waist roll), the knees' and ankles'
# lead, gearhead and supply and the gait's timing searched for the fastest
# walk that meets the capability walk criterion (as walk_0_4.yaml).
name: walk_0_4_six
description: RE 50 thighs (fixed) and knees, RE 40 ankles and waist roll; knee and ankle reductions and supplies, gait timing; max cruise speed
base: walk_fast
set:
  drives: dc_motor
  controller.params.drive_plan.enabled: false
  controller.params.gait.steps: 8
  duration: 14
  drive_overrides.thigh.motor: RE50_578296
  drive_overrides.thigh.supply_voltage: 48
  drive_overrides.thigh.current_limit: 42.1
  drive_overrides.thigh.gearhead: 4.8
  drive_overrides.thigh.screw_lead: 0.006
  drive_overrides.knee.motor: RE50_578296
  drive_overrides.knee.current_limit: 42.1
  drive_overrides.waist_roll.motor: RE40_148867
  drive_overrides.waist_roll.supply_voltage: 24
  drive_overrides.waist_roll.current_limit: 23.4
variables:
  - path: drive_overrides.knee.screw_lead
    min: 0.004
    max: 0.010
  - path: drive_overrides.knee.gearhead
    choice: [3.7, 4.8, 5.8]
  - path: drive_overrides.knee.supply_voltage
    min: 24
    max: 48
  - path: drive_overrides.ankle_pitch.screw_lead
    min: 0.004
    max: 0.010
  - path: drive_overrides.ankle_pitch.gearhead
    choice: [3.7, 4.8, 5.8]
  - path: drive_overrides.ankle_pitch.supply_voltage
    min: 24
    max: 48
  - path: controller.params.gait.single_support_time
    min: 0.40
    max: 0.65
  - path: controller.params.gait.double_support_time
    min: 0.10
    max: 0.25
objective:
  key: walk.cruise_speed_mps
  goal: max
constraints:
  - key: fell
    equals: false
  - key: distance_forward_m
    min: 1.8
  - key: zmp_inside_planned_single_support_fraction
    min: 0.98
  - key: drives.joints.*.winding_temp_margin_c
    min: 0
algorithm:
  name: gaco
  population: 10
  generations: 11
  seed: 1
