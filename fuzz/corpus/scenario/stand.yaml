# Stand still: PD hold of the `stand` keyframe on every actuator.
name: stand
description: PD hold of the stand keyframe (knees 24 deg, feet flat) for 5 s
model: model/scene.xml
duration: 5.0
initial:
  keyframe: stand
seed: 1
controller:
  name: stand
  params:
    keyframe: stand
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
