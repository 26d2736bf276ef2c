# The thesis's Ch. 5 roll motion on the whole robot (spec §5.2, eq 5.19):
# support ankle roll 0 -> 10 deg and support waist roll 0 -> -10 deg by a
# cubic in 1 s. The other leg plays the same angles, so both feet stay flat
# and the pelvis level: the motion shifts the weight over the support (left)
# foot in double support, then holds it there.
name: roll_sway
description: Ch. 5 cubic roll sway over the left foot (double support, weight shifted)
model: model/scene.xml
duration: 3.0
initial:
  keyframe: stand
seed: 1
controller:
  name: roll_sway
  params:
    keyframe: stand
    support: left
    start: 0.5
    duration: 1.0
    ankle_roll_deg: 10
    waist_roll_deg: -10
    swing_follows: true
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
