# kubir optimize (docs/OPTIMIZE.md): the leg-pitch drives and the gait's
# timing that maximise KUBIR's sustained walking speed within its drives.
# walk_fast's preview gait (0.25 m steps), 8 steps, on the dc_motor drives;
# "sustained" as docs/CAPABILITIES.md's judge_walk: no fall, >= 90 % of the
# planned 2 m walked, the model ZMP >= 1 cm inside for >= 98 % of the
# planned single support, every winding below its maximum.
name: leg_drives
description: leg-pitch screw lead, gearhead, knee motor and supply, gait timing; max cruise speed
base: walk_fast_ideal
set:
  drives: dc_motor
  # the timing is a design variable here: the walk's drive plan, which would
  # stretch it (docs/WALKING.md "Walking within the drives"), off, as in
  # docs/CAPABILITIES.md's searches
  controller.params.drive_plan.enabled: false
  controller.params.gait.steps: 8
  duration: 16
variables:
  # the six leg screws' lead (thigh, knee, ankle pitch; KUBIR's: 2 mm)
  - path: [drive_overrides.thigh.screw_lead, drive_overrides.knee.screw_lead,
           drive_overrides.ankle_pitch.screw_lead]
    min: 0.002
    max: 0.012
  # their gearheads: GP 32 ratios (KUBIR's 5.8)
  - path: [drive_overrides.thigh.gearhead, drive_overrides.knee.gearhead,
           drive_overrides.ankle_pitch.gearhead]
    choice: [3.7, 4.8, 5.8]
  # the knee motors: KUBIR's RE 40 24 V or the EC-4pole 30 24 V
  # (model/motors.csv), at the knee's current limit
  - path: drive_overrides.knee.motor
    choice: [RE40_148867, EC4P30_305013]
  # the knees' supply (KUBIR's 24 V)
  - path: drive_overrides.knee.supply_voltage
    min: 24
    max: 48
  # the gait's timing (walk_fast's 0.45 s + 0.15 s)
  - path: controller.params.gait.single_support_time
    min: 0.45
    max: 1.0
  - path: controller.params.gait.double_support_time
    min: 0.15
    max: 0.4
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
