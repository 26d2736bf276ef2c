# kubir optimize (docs/OPTIMIZE.md) on the design space of the capability
# study's largest grid sweep, scenarios/sweeps/drive_lead_motor.yaml run by
# `scripts/capability.py walk --design ... --base walk_fast_ideal --lengths
# 0.2 --scales 1:4 --rounds 7` (docs/CAPABILITIES.md "Lead x motor": 20
# designs, 140 runs, best 0.305 m/s: RE 40 48 V, 8 mm, 1.139 x walk_fast's
# times): the leg screws' lead, the knee and ankle-pitch motor (one of the
# grid's four, each with its supply and current limit) and the gait's two
# support times (the grid scales both together; here each is free), on
# walk_fast's gait at 0.2 m steps, 8 steps, KUBIR's drives, the walk's drive
# plan off (the timing is a variable), the capability walk criterion as
# constraints. 70 evaluations against the grid's 128 (docs/OPTIMIZE.md).
name: lead_motor
description: the lead x motor grid's design space (0.2 m steps); max cruise speed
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
variables:
  # the knee and ankle-pitch motor, as the grid's four (model/motors.csv;
  # each at its supply and drive_motor.yaml's current limit): one choice,
  # one value per path
  - path: [drive_overrides.knee.motor, drive_overrides.knee.supply_voltage,
           drive_overrides.knee.current_limit,
           drive_overrides.ankle_pitch.motor,
           drive_overrides.ankle_pitch.supply_voltage,
           drive_overrides.ankle_pitch.current_limit]
    choice:
      - [RE40_148867, 24, 24, RE40_148867, 24, 24]        # KUBIR's
      - [RE40_148877, 48, 12.4, RE40_148877, 48, 12.4]    # its 48 V winding
      - [RE50_578296, 24, 42.1, RE50_578296, 24, 42.1]
      - [EC4P30_305013, 24, 27.9, EC4P30_305013, 24, 27.9]
  # the six leg screws' lead, as the grid's 2-10 mm (KUBIR's 2 mm)
  - path: [drive_overrides.thigh.screw_lead, drive_overrides.knee.screw_lead,
           drive_overrides.ankle_pitch.screw_lead]
    min: 0.002
    max: 0.010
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
  generations: 6
  seed: 1
