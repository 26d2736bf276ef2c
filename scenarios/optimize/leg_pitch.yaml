# kubir optimize (docs/OPTIMIZE.md) on the issue's whole list of leg-pitch
# drive choices at once: the six leg screws' lead, their gearhead ratio, the
# knee and ankle-pitch supply voltage and motor, with the gait's two support
# times, on walk_fast's gait at 0.2 m steps, 8 steps, KUBIR's drives, the
# walk's drive plan off (the timing is a variable), the capability walk
# criterion as constraints. The capability study searched these choices in
# five grid sweeps with a time-scale bisection each (docs/CAPABILITIES.md:
# lead 63 runs, lead x motor 128, motor 30, gearhead 35, voltage 28: 284
# runs; at 90a2d3d best 0.305 m/s, RE 40 48 V at 48 V, 8 mm, 5.8:1, 1.139 x
# walk_fast's times). Every value of those grids is inside this box.
# Measured at perf27d (docs/OPTIMIZE.md; the study re-run there: 284 runs,
# best 0.3003 m/s, RE 40 24 V, 8 mm, 5.8:1): 0.3022 m/s at the 79th of 210
# evaluations, 0.3206 m/s at the end (RE 40 24 V at 26.5 V, 3.04 mm, 2.5:1,
# 0.450 + 0.215 s a step); 4 min with --jobs 2 on the idle 2-core machine.
name: leg_pitch
description: lead, gearhead, supply and motor of the leg-pitch drives (0.2 m steps); max cruise speed
base: walk_fast_ideal
set:
  drives: dc_motor
  controller.params.drive_plan.enabled: false
  controller.params.gait.steps: 8
  controller.params.gait.step_length: 0.2
  # the slowest timing below (1.8 + 0.6 s a step): 1.3 s start, 9 steps,
  # 0.8 s stop and settling
  duration: 25
  # KUBIR's own drives written out, so the variables below have their keys
  # in the scenario (a swept key must be there)
  drive_overrides.knee.motor: RE40_148867
  drive_overrides.knee.supply_voltage: 24
  drive_overrides.knee.current_limit: 24
  drive_overrides.ankle_pitch.motor: RE40_148867
  drive_overrides.ankle_pitch.supply_voltage: 24
  drive_overrides.ankle_pitch.current_limit: 24
  drive_overrides.thigh.screw_lead: 0.002
  drive_overrides.thigh.gearhead: 5.8
variables:
  # the knee and ankle-pitch motor, the grid's four (model/motors.csv), each
  # at drive_motor.yaml's current limit: one choice, one value per path
  - path: [drive_overrides.knee.motor, drive_overrides.knee.current_limit,
           drive_overrides.ankle_pitch.motor,
           drive_overrides.ankle_pitch.current_limit]
    choice:
      - [RE40_148867, 24, RE40_148867, 24]        # KUBIR's
      - [RE40_148877, 12.4, RE40_148877, 12.4]    # its 48 V winding
      - [RE50_578296, 42.1, RE50_578296, 42.1]
      - [EC4P30_305013, 27.9, EC4P30_305013, 27.9]
  # their supply, as drive_voltage.yaml's 24-48 V (KUBIR's 24 V)
  - path: [drive_overrides.knee.supply_voltage,
           drive_overrides.ankle_pitch.supply_voltage]
    min: 24
    max: 48
  # the six leg screws' lead, as the grids' 2-10 mm (KUBIR's 2 mm)
  - path: [drive_overrides.thigh.screw_lead, drive_overrides.knee.screw_lead,
           drive_overrides.ankle_pitch.screw_lead]
    min: 0.002
    max: 0.010
  # their gearhead, drive_gearhead.yaml's ratios (KUBIR's GP 32 5.8:1)
  - path: [drive_overrides.thigh.gearhead, drive_overrides.knee.gearhead,
           drive_overrides.ankle_pitch.gearhead]
    choice: [1, 2.5, 3.7, 4.8, 5.8]
  # the gait's timing: walk_fast's 0.45 + 0.15 s times 1 to 4, the grid's
  # time-scale range
  - path: controller.params.gait.single_support_time
    min: 0.45
    max: 1.8
  - path: controller.params.gait.double_support_time
    min: 0.15
    max: 0.6
objective:
  key: walk.cruise_speed_mps
  goal: max
constraints:
  - key: fell
    equals: false
  # 90 % of the planned 8 x 0.2 m (capability.py's DISTANCE_MIN_SHARE)
  - key: distance_forward_m
    min: 1.44
  - key: zmp_inside_planned_single_support_fraction
    min: 0.98
  - key: drives.joints.*.winding_temp_margin_c
    min: 0
algorithm:
  name: gaco
  population: 10
  generations: 20
  seed: 1
