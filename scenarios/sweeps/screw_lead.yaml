# Motor demand in the walk against the ball-screw lead of the six leg screws
# (thesis §4.1, eq 4.4; the model's lead is 2 mm): a model override, through
# the screw actuators' gear (gear = eta 2 pi 5.8 / lead) and the slides'
# reflected inertia (x 1/lead^2). 3 points of the full walk_forward;
# results in docs/SWEEPS.md.
name: screw_lead
description: walk_forward with ball-screw leads 1, 2, 4 mm
base: walk_forward_ideal
axes:
  - path: model_overrides.motors.screw.screw_lead
    values: [0.001, 0.002, 0.004]
