controller:
  name: walk
  params:
    gait: {step_length: 0x1p-3, steps: {}}
