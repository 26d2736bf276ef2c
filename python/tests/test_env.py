"""KubirEnv against Gymnasium's API contract (our own check_env: Debian 12
has no gymnasium)."""

import numpy as np
import pytest

import kubir

EPISODE = 0.2  # [s] short episodes: 20 steps of 10 ms


@pytest.fixture
def env():
    return kubir.KubirEnv("stand", control_period=0.01, episode_time=EPISODE)


def test_spaces(env):
    obs, info = env.reset(seed=0)
    assert isinstance(env.observation_space, kubir.Box)
    assert obs.dtype == np.float64 and obs.shape == env.observation_space.shape
    assert env.observation_space.contains(obs)
    assert env.action_space.shape == (25,)
    assert np.all(env.action_space.low < env.action_space.high)
    for _ in range(5):
        assert env.action_space.contains(env.action_space.sample())
    assert isinstance(info, dict)


def test_reset_and_step_signatures(env):
    out = env.reset(seed=1)
    assert isinstance(out, tuple) and len(out) == 2
    out = env.step(env.action_space.sample())
    assert isinstance(out, tuple) and len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert isinstance(obs, np.ndarray) and env.observation_space.contains(obs)
    assert isinstance(reward, float) and np.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict) and info["time"] == pytest.approx(0.01)


def test_same_seed_same_episode(env):
    def episode(seed):
        env.reset(seed=seed)
        return [env.step(env.action_space.sample())[:2] for _ in range(5)]
    a, b = episode(7), episode(7)
    for (oa, ra), (ob, rb) in zip(a, b):
        np.testing.assert_array_equal(oa, ob)
        assert ra == rb
    c = episode(8)  # another seed: other sampled actions
    assert not np.array_equal(a[-1][0], c[-1][0])


def test_observation_is_a_copy_of_the_sensors(env):
    obs, _ = env.reset(seed=0)
    np.testing.assert_array_equal(obs, env.sim.sensordata)
    keep = obs.copy()
    env.step(env.sim.targets.copy())
    np.testing.assert_array_equal(obs, keep)


def test_holding_the_pose_is_rewarded_until_truncation(env):
    env.reset(seed=0)
    hold = env.sim.targets.copy()
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(hold)
        steps += 1
        assert not terminated
        assert reward > 0.99  # alive, no drift to speak of, no effort
        if truncated:
            break
    assert steps == round(EPISODE / 0.01)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(hold)


def test_a_fall_terminates():
    env = kubir.KubirEnv("stand", episode_time=3.0)
    env.reset(seed=0)
    limp = env.action_space.high.copy()  # every joint to its upper limit
    for _ in range(300):
        obs, reward, terminated, truncated, info = env.step(limp)
        if terminated:
            break
    assert terminated and not truncated and info["fell"]
    assert reward < 0.5  # no alive bonus on the falling step


def test_bad_actions_raise(env):
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(3,\)"):
        env.step(np.zeros(3))
    bad = env.sim.targets.copy()
    bad[4] = np.nan
    with pytest.raises(ValueError, match=r"action\[4\]"):
        env.step(bad)
    with pytest.raises(TypeError, match="array of numbers"):
        env.step("forward")
    with pytest.raises(TypeError, match="seed"):
        env.reset(seed="one")
    env.step(env.sim.targets.copy())  # still usable


def test_step_before_reset_raises():
    env = kubir.KubirEnv("stand")
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(25))
    with pytest.raises(ValueError, match="control_period"):
        kubir.KubirEnv("stand", control_period=0.0105)
