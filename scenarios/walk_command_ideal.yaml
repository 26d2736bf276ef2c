# drives: ideal -- the ideal-drive comparison variant of walk_command.yaml; on KUBIR's drives see walk_command.yaml. Before the split this file was walk_command.yaml; measured at 1f1cf1a with drives: dc_motor (KUBIR's own; docs/WALKING.md "Walking within the drives"): no time scale up to 8 fits its drives (drive_plan.feasible false; walked at 8 x), and in the shipped 52 s it covers 0.27 m (ideal -0.02 m), turns 54 deg (ideal 180 deg); so its goal needs ideal drives. KUBIR's fastest sustained walk on its drives is walk_drives.yaml (docs/CAPABILITIES.md).
drives: ideal
# Walking on a velocity command (issue 13): forward 2 m, stop, four side steps
# to the left, a 180 deg turn in place, back 2 m. The footsteps come from the
# command in force at each lift-off (gait.command, scenarios/README.md); a
# zero command closes the feet and the robot stands; a command from standing
# starts a new walk. walk_preview's pace (0.65 s single, 0.15 s double
# support, 0.8 s a step), preview generator, stabilizer and landing.replan.
# The times are those of the steps: the first lift-off at 1.45 s, then one
# every 0.8 s, each planning the step after it; a walk from standing lifts
# off 1.15 s after it starts.
#   0 s      0.25 m/s: 0.2 m a step; zero by the 10th lift-off: ten steps
#            and the closing one
#   11.5 s   0.05 m/s left: the left foot 8 cm out, the right one beside it,
#            twice; zero between the 3rd and 4th lift-off: four steps
#   17.5 s   9.375 deg/s: the left foot opens 15 deg, the right one closes
#            parallel; zero between the 23rd and 24th lift-off: 12 pairs,
#            180 deg
#   40 s     0.25 m/s again (now towards the start): ten steps and closing
# docs/WALKING.md ("Walking on command") has what it gives.
name: walk_command_ideal
description: forward 2 m, stop, 4 side steps left, turn 180 deg, back 2 m on a velocity command
model: model/scene.xml
duration: 52.0
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      command:
        - {t: 0, vx: 0.25}
        - {t: 8.2, vx: 0}
        - {t: 11.5, vy: 0.05}
        - {t: 14.7, vy: 0}
        - {t: 17.5, yaw_rate_deg: 9.375}
        - {t: 36.6, yaw_rate_deg: 0}
        - {t: 40.0, vx: 0.25}
        - {t: 48.0, vx: 0}
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 0.65
      double_support_time: 0.15
      start_hold: 0.3
      start_time: 1.0
      stop_time: 0.8
      pelvis_drop: 0.03
      com_shift: 1.0
      com_profile: hermite2
      knee_min_deg: 15
      swing_lift_fraction: 0.05
      land_depth: 0.0
    gains:
      screw_kp: 8.0e5
      screw_kd: 6.0e4
      leg_kp: 6000
      leg_kd: 300
      feedforward: 1.0
    landing:
      force_gain: 2.0e-4
      relax_time: 0.3
      limit: 0.01
      replan: true
    balance:
      enabled: true
      capture_gain: 1.0
      ankle_share: 0.7
      ankle_pitch: true
      double_support: true
      com_kp: 2.4
      com_kd: 0.7
      zmp_margin: 0.02
      roll_kp: 0.5
      waist_limit_deg: 6
outputs:
  log_period: 0.005
fall:
  pelvis_min_height: 0.6
