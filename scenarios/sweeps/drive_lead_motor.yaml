# Design study (issue 28, docs/CAPABILITIES.md): the six leg-pitch screws'
# lead (2, 4, 6, 8, 10 mm; set per group, thigh, knee and ankle pitch,
# as a group's actuators may be in one group only) for each knee and ankle-pitch motor from the
# catalogue (model/motors.csv, sources: model/README.md "Drives"): RE 40 24 V
# (KUBIR's), RE 40 48 V, RE 50 200 W 24 V, EC-4pole 30 200 W 24 V, each at
# its nominal voltage with drive_motor.yaml's current limit (4 x its
# continuous torque / kM); the thigh keeps its RE 35. Zip mode: one
# (motor, lead) a point, 4 x 5 = 20. The motors' added mass is reported by
# capability.py (model/motors.csv `mass`), not put on the links.
# The figure "fastest walk against lead for each motor":
#   scripts/capability.py walk --design scenarios/sweeps/drive_lead_motor.yaml \
#     --base walk_fast_ideal --lengths 0.2 --scales 1:4 --rounds 7 --out DIR
#   scripts/capability.py report DIR
name: drive_lead_motor
description: walk_forward on KUBIR's drives, leg-pitch screw lead x knee and ankle-pitch motor
base: walk_forward_ideal
mode: zip
set:
  drives: dc_motor
  controller.params.gait.steps: 8
  duration: 22
axes:
  - path: drive_overrides.knee.motor
    values: [RE40_148867, RE40_148867, RE40_148867, RE40_148867, RE40_148867, RE40_148877, RE40_148877, RE40_148877, RE40_148877, RE40_148877, RE50_578296, RE50_578296, RE50_578296, RE50_578296, RE50_578296, EC4P30_305013, EC4P30_305013, EC4P30_305013, EC4P30_305013, EC4P30_305013]
  - path: drive_overrides.ankle_pitch.motor
    values: [RE40_148867, RE40_148867, RE40_148867, RE40_148867, RE40_148867, RE40_148877, RE40_148877, RE40_148877, RE40_148877, RE40_148877, RE50_578296, RE50_578296, RE50_578296, RE50_578296, RE50_578296, EC4P30_305013, EC4P30_305013, EC4P30_305013, EC4P30_305013, EC4P30_305013]
  - path: drive_overrides.knee.supply_voltage
    values: [24, 24, 24, 24, 24, 48, 48, 48, 48, 48, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24]
  - path: drive_overrides.ankle_pitch.supply_voltage
    values: [24, 24, 24, 24, 24, 48, 48, 48, 48, 48, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24]
  - path: drive_overrides.knee.current_limit
    values: [24, 24, 24, 24, 24, 12.4, 12.4, 12.4, 12.4, 12.4, 42.1, 42.1, 42.1, 42.1, 42.1, 27.9, 27.9, 27.9, 27.9, 27.9]
  - path: drive_overrides.ankle_pitch.current_limit
    values: [24, 24, 24, 24, 24, 12.4, 12.4, 12.4, 12.4, 12.4, 42.1, 42.1, 42.1, 42.1, 42.1, 27.9, 27.9, 27.9, 27.9, 27.9]
  - path: drive_overrides.thigh.screw_lead
    values: [0.002, 0.004, 0.006, 0.008, 0.01, 0.002, 0.004, 0.006, 0.008, 0.01, 0.002, 0.004, 0.006, 0.008, 0.01, 0.002, 0.004, 0.006, 0.008, 0.01]
  - path: drive_overrides.knee.screw_lead
    values: [0.002, 0.004, 0.006, 0.008, 0.01, 0.002, 0.004, 0.006, 0.008, 0.01, 0.002, 0.004, 0.006, 0.008, 0.01, 0.002, 0.004, 0.006, 0.008, 0.01]
  - path: drive_overrides.ankle_pitch.screw_lead
    values: [0.002, 0.004, 0.006, 0.008, 0.01, 0.002, 0.004, 0.006, 0.008, 0.01, 0.002, 0.004, 0.006, 0.008, 0.01, 0.002, 0.004, 0.006, 0.008, 0.01]
