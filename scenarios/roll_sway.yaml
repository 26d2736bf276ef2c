# The thesis's Ch. 5 roll motion on the whole robot (thesis §5.3, eq 5.19):
# support ankle roll 0 -> 10 deg and support waist roll 0 -> -10 deg by a
# cubic in 1 s. The other leg plays the same angles, so both feet stay flat
# and the pelvis level.
#
# Physically sensible choice: a weight transfer in double support. The
# 10 deg sweep carries the COM ~18 cm sideways (1.05 m per rad of ankle roll
# on this model), more than the 16 cm wide sole can hold, so on one foot it
# would tip the robot over; and the 1 s cubic's peak acceleration moves the
# ZMP ~10 cm ahead of the COM at both ends. So the robot first leans 4 deg
# toward the right foot, slowly (pre-shift, 1 s, COM ~7 cm right); then the
# thesis's sweep, relative to that pose, carries the weight across onto the
# left (support) foot and ends with the COM ~8.5 cm left, near the foot's
# centre. Measured: ZMP >= 1 cm inside the two-foot polygon throughout, both
# feet stay down, ankle roll within 0.7 deg of the cubic.
name: roll_sway
description: Ch. 5 cubic roll sway onto the left foot (double support, weight transfer)
model: model/scene.xml
duration: 3.5
initial:
  keyframe: stand
seed: 1
controller:
  name: roll_sway
  params:
    keyframe: stand
    support: left
    preshift_start: 0.2     # s
    preshift_duration: 1.0  # s
    preshift_deg: -4        # ankle rolls; waist rolls get +4
    start: 1.5              # s: the thesis's t = 0
    duration: 1.0           # s: t_f of eq 5.19
    ankle_roll_deg: 10      # theta1: 0 -> 10 deg
    waist_roll_deg: -10     # theta2: 0 -> -10 deg
    swing_follows: true
    leg_kp: 6000            # N m/rad at the joint: the roll joints carry the sway
    leg_kd: 100
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
