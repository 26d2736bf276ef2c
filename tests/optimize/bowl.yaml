# The known-optimum test's scenario (tests/optimize_*_test.cc): the test
# plugin test_bowl writes summary.json `bowl.f`, an analytic function of its
# parameters x and y with its minimum 0 at (0.3, -0.2); a few steps of the
# one-joint pendulum rig, so that an evaluation costs a process start.
name: bowl
model: ../plugins/pendulum.xml
duration: 0.01
controller:
  name: test_bowl
  params:
    x: 0
    y: 0
outputs: {log_period: 0.01, model_mjb: false}
