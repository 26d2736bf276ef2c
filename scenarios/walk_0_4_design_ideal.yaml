# walk_0_4_design.yaml's gait on ideal torque sources (issue 28;
# docs/CAPABILITIES.md "What KUBIR needs for 0.4 m/s"), 30 steps for a long
# cruise: the run whose actuator torques and speeds scripts/drive_demand.py
# carries to every catalogue design (`build/kubir run
# scenarios/walk_0_4_design_ideal.yaml --out DIR`, then `scripts/drive_demand.py
# DIR`). Measured at ca5ebb3 + branch answer28: no fall, 8.68 m, cruise
# 0.449 m/s, model ZMP inside 0.9997 (with 8 steps, as the design: 0.444 m/s,
# 0.999).
drives: ideal
name: walk_0_4_design_ideal
description: walk_0_4_design's gait on ideal drives, 30 steps of 0.25 m at 0.467 s single and 0.175 s double support, the demand run of scripts/drive_demand.py
model: model/scene.xml
duration: 24.993
initial:
  keyframe: stand
seed: 1
controller:
  name: walk
  params:
    gait:
      generator: preview
      steps: 30
      step_length: 0.25
      step_width: 0.20
      swing_height: 0.04
      single_support_time: 0.4671405987931506
      double_support_time: 0.17456121305819078
      turn_deg: 0
      start_hold: 0.3
      start_time: 1.0
      stop_time: 0.8
      pelvis_drop: 0.03
      com_shift: 1.0
      com_profile: hermite2
      knee_min_deg: 15
      swing_lift_fraction: 0.05
      land_depth: 0.0
    drive_plan:
      enabled: false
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
  model_mjb: false
fall:
  pelvis_min_height: 0.6
