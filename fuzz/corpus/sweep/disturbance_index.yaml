base: walk_push
axes:
  - path: disturbances[0].force[1]
    values: [20, 40]
