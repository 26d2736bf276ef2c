# kubir optimize (docs/OPTIMIZE.md), the search behind
# scenarios/walk_0_4_design.yaml (docs/CAPABILITIES.md "What KUBIR needs for
# 0.4 m/s"): walk_fast's gait (0.25 m steps, 8 steps) with the six leg
# screws' motor the RE 50 200 W 24 V (model/motors.csv; the only catalogue
# motor whose heat a 0.4 m/s walk leaves below its maximum for minutes:
# scripts/drive_demand.py) and an RE 40 24 V waist roll; their lead,
# gearhead and supply, and the gait's timing, for the fastest walk that
# meets the capability walk criterion (as leg_drives.yaml: no fall, >= 90 %
# of the planned 2 m, the model ZMP >= 1 cm inside for >= 98 % of the
# planned single support, every winding below its maximum).
name: walk_0_4
description: RE 50 leg screws, lead, gearhead, supply, gait timing; max cruise speed
base: walk_fast
set:
  drives: dc_motor
  controller.params.drive_plan.enabled: false
  controller.params.gait.steps: 8
  # the slowest timing below (0.65 + 0.25 s a step) walks 8 steps in 13.2 s
  duration: 14
  drive_overrides.screw.motor: RE50_578296
  # 4 x the RE 50's 405 mN m continuous torque / kM (the model's rule)
  drive_overrides.screw.current_limit: 42.1
  drive_overrides.waist_roll.motor: RE40_148867
  drive_overrides.waist_roll.supply_voltage: 24
  drive_overrides.waist_roll.current_limit: 23.4
variables:
  # the six leg screws' lead (KUBIR's 2 mm)
  - path: drive_overrides.screw.screw_lead
    min: 0.004
    max: 0.010
  # their gearheads: the GP 32 one-stage ratios (KUBIR's 5.8)
  - path: drive_overrides.screw.gearhead
    choice: [3.7, 4.8, 5.8]
  # the supply of the RE 50 24 V winding (the ADS 50/5's range ends at 50 V)
  - path: drive_overrides.screw.supply_voltage
    min: 24
    max: 48
  # the gait's timing (walk_fast's 0.45 s + 0.15 s)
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
