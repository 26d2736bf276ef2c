# Push recovery map of walk_forward (through walk_push, the same walk with a
# 0.2 s push on the trunk): lateral push force and direction (one vector
# value: +y pushes the robot to its left, -y to its right) x the push's
# start time in the gait (the phases of docs/WALKING.md's push table).
# 4 x 5 = 20 points; results in docs/SWEEPS.md.
name: push_map
description: walk_push, lateral push force/direction x push time (gait phase)
base: walk_push_ideal
axes:
  - path: disturbances[0].force
    values: [[0, 60, 0], [0, -60, 0], [0, 100, 0], [0, -100, 0]]
  # 11.0 start of single support, 11.5 start of double support, 12.1 mid
  # double support, 12.6 late double support, 12.9 mid single support
  - path: disturbances[0].start
    values: [11.0, 11.5, 12.1, 12.6, 12.9]
