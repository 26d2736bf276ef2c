base: stand
mode: zip
axes:
  - path: duration
    range: {start: 0.1, stop: 0.3, count: 3}
  - path: seed
    values: [1, 2, 3]
