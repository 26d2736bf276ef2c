base: walk_forward
axes:
  - path: seed
    random: {min: 0, max: 9, count: 3, seed: 1}
