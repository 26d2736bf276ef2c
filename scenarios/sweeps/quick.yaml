# The smallest sweep: 4 points of a 2 s walk_forward (start hold, the
# pelvis lowering, the first weight shift): the balance loop on and off,
# two pelvis drops. The README's example and the tests' sweep.
name: quick
description: walk_forward for 2 s, balance on/off x pelvis drop
base: walk_forward_ideal
set:
  duration: 2
axes:
  - path: controller.params.balance.enabled
    values: [true, false]
  - path: controller.params.gait.pelvis_drop
    values: [0.03, 0.04]
