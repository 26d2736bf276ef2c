# bowl.yaml with the bowl's minimum moved to x = 0.5 (the plugin's x0): a
# second base for tests/optimize_cli_test.cc (every design runs on both).
name: bowl_shifted
model: ../plugins/pendulum.xml
duration: 0.01
controller:
  name: test_bowl
  params:
    x: 0
    y: 0
    x0: 0.5
outputs: {log_period: 0.01, model_mjb: false}
