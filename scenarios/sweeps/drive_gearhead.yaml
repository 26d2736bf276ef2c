# Design study (issue 28, docs/CAPABILITIES.md): the leg-pitch drives'
# gearhead ratio (the model's: 5.8:1, GP 32 S). 3.7, 4.8 and 5.8 are GP 32
# one-stage ratios (MOTORS.md §4 [F]; 4.8:1 is also a GP 32 S, 363972);
# 1 (the screw on the motor shaft) and 2.5 are no GP 32 ratio [I], there to
# show the trend. Gear and rotor armature scale with the ratio.
# As a sweep: walk_forward's gait (8 steps) on each ratio; the fastest
# sustained walk of each:
#   scripts/capability.py walk --design scenarios/sweeps/drive_gearhead.yaml --out DIR
name: drive_gearhead
description: walk_forward on KUBIR's drives, leg-pitch gearhead 1-5.8
base: walk_forward_ideal
set:
  drives: dc_motor
  controller.params.gait.steps: 8
  duration: 22
axes:
  - path: drive_overrides.screw.gearhead
    values: [1, 2.5, 3.7, 4.8, 5.8]
