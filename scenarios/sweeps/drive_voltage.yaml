# Design study (issue 28, docs/CAPABILITIES.md): the leg-pitch drives'
# supply voltage, the same factor 1, 1.25, 1.5, 2 on the RE 40s (knee, ankle
# pitch: 24 V nominal) and the thigh's RE 35 (15 V nominal); zip mode, one
# factor a point. The no-load speed grows with the voltage (MOTORS.md §6):
# at 2 x the RE 40 would pass its 12 000 rpm maximum speed and the GP 32 S's
# 8000 rpm input (counted in summary.json `overloads`, never enforced).
# As a sweep: walk_forward's gait (8 steps) at each supply; the fastest
# sustained walk of each:
#   scripts/capability.py walk --design scenarios/sweeps/drive_voltage.yaml --out DIR
name: drive_voltage
description: walk_forward on KUBIR's drives, leg-pitch supply x 1-2
base: walk_forward_ideal
mode: zip
set:
  drives: dc_motor
  controller.params.gait.steps: 8
  duration: 22
axes:
  - path: drive_overrides.knee.supply_voltage
    values: [24, 30, 36, 48]
  - path: drive_overrides.ankle_pitch.supply_voltage
    values: [24, 30, 36, 48]
  - path: drive_overrides.thigh.supply_voltage
    values: [15, 18.75, 22.5, 30]
