"""kubir.Sim: views of mjData, the runner's step, controllers from Python."""

import numpy as np
import pytest

import kubir
from stand_pd_push import StandPd

LOG_EVERY = 5  # physics steps per log row in stand (5 ms / 1 ms)
# a unit quaternion's renormalization moves an entry by at most an ulp of 1
QUAT_ULP = np.finfo(float).eps


def test_steps_are_the_runners():
    """Sim's states are kubir.run's logged states. A row is logged after
    the next step's mj_step1, which renormalizes the free joint's
    quaternion (qpos[3:7]) in place: that may move it by an ulp."""
    rows = 40
    r = kubir.run("stand", duration=rows * LOG_EVERY * 0.001)
    sim = kubir.Sim("stand")
    nq, nv = len(sim.qpos), len(sim.qvel)
    quat = slice(3, 7)
    rest = np.r_[0:3, 7:nq]
    for i in range(rows):
        q = np.array([r.log[f"qpos_{j}"][i] for j in range(nq)])
        v = np.array([r.log[f"qvel_{j}"][i] for j in range(nv)])
        np.testing.assert_array_equal(sim.qpos[rest], q[rest], f"row {i}")
        np.testing.assert_array_equal(sim.qvel, v, f"row {i}")
        np.testing.assert_allclose(sim.qpos[quat], q[quat], rtol=0,
                                   atol=QUAT_ULP, err_msg=f"row {i}")
        assert sim.time == r.log["time"][i]
        sim.step(LOG_EVERY)


def test_views_write_into_the_simulation():
    sim = kubir.Sim("stand")
    q, ctrl = sim.qpos, sim.ctrl
    assert not q.flags.owndata and q.base is not None
    q[2] += 0.05  # the pelvis up by 5 cm
    assert sim.qpos[2] == q[2]
    sim.step(1)
    assert q[2] == sim.qpos[2]  # the old view follows the state
    other = kubir.Sim("stand")
    other.step(1)
    assert sim.qpos[2] > other.qpos[2] + 0.04
    assert len(ctrl) == 25 and len(sim.sensordata) == 78
    assert sim.qvel.shape == (len(sim.qpos) - 1,)


def test_reset_repeats_the_run():
    sim = kubir.Sim("stand")
    q_view = sim.qpos
    sim.step(200)
    first = sim.qpos.copy()
    sim.reset(sim.seed)
    assert sim.time == 0
    sim.step(200)
    np.testing.assert_array_equal(sim.qpos, first)
    np.testing.assert_array_equal(q_view, first)  # views survive reset


def test_python_pd_is_the_stand_controller():
    """The Python PD of examples/stand_pd_push.py computes what the C++
    `stand` controller computes: the same states, bit for bit."""
    cpp = kubir.Sim("stand")
    py = kubir.Sim("stand", controller=StandPd())
    for _ in range(5):
        cpp.step(60)
        py.step(60)
        np.testing.assert_array_equal(py.qpos, cpp.qpos)


def test_callable_sees_each_step():
    times = []
    sim = kubir.Sim("stand", controller=lambda s: times.append(s.time))
    sim.step(10)
    assert times == pytest.approx([0.001 * i for i in range(10)])


def test_callable_exception_propagates_and_the_sim_lives():
    def bad(s):
        if s.time > 0.0045:
            raise ZeroDivisionError("from the controller")
    sim = kubir.Sim("stand", controller=bad)
    with pytest.raises(ZeroDivisionError, match="from the controller"):
        sim.step(10)
    assert sim.time == pytest.approx(0.005)
    sim.reset()
    sim.step(3)


def test_nan_control_fails_the_step_until_reset():
    def nan(s):
        s.ctrl[0] = np.nan
    sim = kubir.Sim("stand", controller=nan)
    with pytest.raises(kubir.RunFailed, match="diverged"):
        sim.step(5)
    with pytest.raises(kubir.RunFailed, match="reset"):
        sim.step(1)
    sim.reset()
    assert sim.time == 0 and np.all(np.isfinite(sim.qpos))


def test_targets_pd_holds_and_refuses_nan():
    sim = kubir.Sim("stand", controller="targets")
    start = sim.qpos.copy()
    sim.step(300)
    assert not sim.fell
    assert abs(sim.qpos[2] - start[2]) < 0.01  # pelvis height held to 1 cm
    sim.targets[3] = np.nan
    with pytest.raises(ValueError, match=r"targets\[3\]"):
        sim.step(1)
    with pytest.raises(AttributeError, match="targets"):
        kubir.Sim("stand").targets


def test_no_control_falls():
    sim = kubir.Sim("stand", controller=lambda s: None)  # ctrl stays 0
    # stand runs on KUBIR's drives: the rotors' inertia through the screws
    # and gearheads (armature) and their friction slow the collapse, which
    # ends at 4.75 s (measured); 8 s of steps leave room for it
    for _ in range(160):
        sim.step(50)
        if sim.fell:
            break
    assert sim.fell and sim.fall_time > 0 and sim.fall_reason


def test_bad_arguments():
    with pytest.raises(TypeError, match="controller must be"):
        kubir.Sim("stand", controller=3)
    with pytest.raises(kubir.ScenarioError, match="controller 'pd'"):
        kubir.Sim("stand", controller="pd")
    with pytest.raises(kubir.ScenarioError, match="nope"):
        kubir.Sim("nope")
    sim = kubir.Sim("stand")
    with pytest.raises(TypeError):
        sim.step("ten")
    with pytest.raises(ValueError, match=">= 0"):
        sim.step(-1)
    with pytest.raises(TypeError):
        sim.reset(-3)
