# Which step length and timing KUBIR's motors allow: walk_forward shortened
# to 6 steps, step length (the walk controller allows up to 0.3 m) x
# single-support time (double support kept at 1.2 s). The table's fell,
# speed_mps, peak_ratio_* and p95_ratio_* columns answer it.
# 4 x 4 = 16 points; results in docs/SWEEPS.md.
name: design_step
description: walk_forward (6 steps), step length x single-support time
base: walk_forward_ideal
set:
  controller.params.gait.steps: 6
  duration: 18
axes:
  - path: controller.params.gait.step_length
    values: [0.1, 0.2, 0.25, 0.3]
  - path: controller.params.gait.single_support_time
    values: [0.4, 0.5, 0.6, 0.8]
