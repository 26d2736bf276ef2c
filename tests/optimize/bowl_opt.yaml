# kubir optimize on the bowl (tests/optimize_*_test.cc, docs/OPTIMIZE.md):
# minimise bowl.f over x, y in [-1, 1]; its optimum is (0.3, -0.2), f = 0.
# The constraint x + y <= 0.9 does not bind there.
name: bowl
base: bowl.yaml
variables:
  - path: controller.params.x
    min: -1
    max: 1
  - path: controller.params.y
    min: -1
    max: 1
objective:
  key: bowl.f
  goal: min
constraints:
  - key: bowl.g
    max: 0.9
algorithm:
  name: gaco
  population: 8
  generations: 7
  seed: 1
