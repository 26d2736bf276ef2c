base: walk_forward
axes:
  - path: controller.params.nosuch
    values: [1]
