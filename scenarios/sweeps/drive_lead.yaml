# Design study (issue 28, docs/CAPABILITIES.md): the six leg-pitch ball
# screws' lead on KUBIR's drives (the model's: 2 mm, the GP 32 S), from 2 mm
# past 10 mm. A longer lead trades the motor's speed for force: the knee's
# RE 40 runs into its voltage line at 43.6 mm/s of screw with 2 mm
# (docs/DRIVES.md), 4 x faster with 8 mm for 4 x the torque per newton.
# As a sweep: walk_forward's own gait (8 steps of 0.2 m, 0.5 s + 1.2 s) on
# each lead; the fastest sustained walk of each lead:
#   scripts/capability.py walk --design scenarios/sweeps/drive_lead.yaml --out DIR
name: drive_lead
description: walk_forward on KUBIR's drives, leg-pitch screw lead 2-16 mm
base: walk_forward_ideal
set:
  drives: dc_motor
  controller.params.gait.steps: 8
  duration: 22
axes:
  - path: drive_overrides.screw.screw_lead
    values: [0.002, 0.003, 0.004, 0.005, 0.006, 0.008, 0.010, 0.012, 0.016]
