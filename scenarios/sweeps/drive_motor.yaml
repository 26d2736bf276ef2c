# Design study (issue 28, docs/CAPABILITIES.md): the knee and ankle-pitch
# motor from the catalogue (model/motors.csv; its sources: model/README.md
# "Drives"), each at its nominal voltage, with the amplifier's current limit
# by the model's rule (4 x the motor's continuous torque / kM, the [U] of
# model/README.md): RE 40 24 V (KUBIR's), RE 40 48 V, RE 50 200 W 24 V and
# 48 V, EC-4pole 30 200 W 24 V and 48 V. The motors' added mass
# (model/motors.csv `mass`) is not put on the links here; capability.py
# reports it. Zip mode: one motor a point.
# As a sweep: walk_forward's gait (8 steps) on each motor; the fastest
# sustained walk of each:
#   scripts/capability.py walk --design scenarios/sweeps/drive_motor.yaml --out DIR
name: drive_motor
description: walk_forward on KUBIR's drives, knee and ankle-pitch motor from the catalogue
base: walk_forward_ideal
mode: zip
set:
  drives: dc_motor
  controller.params.gait.steps: 8
  duration: 22
axes:
  - path: drive_overrides.knee.motor
    values: [RE40_148867, RE40_148877, RE50_578296, RE50_578298, EC4P30_305013, EC4P30_305015]
  - path: drive_overrides.ankle_pitch.motor
    values: [RE40_148867, RE40_148877, RE50_578296, RE50_578298, EC4P30_305013, EC4P30_305015]
  - path: drive_overrides.knee.supply_voltage
    values: [24, 48, 24, 48, 24, 48]
  - path: drive_overrides.ankle_pitch.supply_voltage
    values: [24, 48, 24, 48, 24, 48]
  - path: drive_overrides.knee.current_limit
    values: [24, 12.4, 42.1, 18, 27.9, 13.5]
  - path: drive_overrides.ankle_pitch.current_limit
    values: [24, 12.4, 42.1, 18, 27.9, 13.5]
