"""A KUBIR environment with Gymnasium's API, without depending on gymnasium
(Debian 12 has no package of it): reset(seed) -> (obs, info),
step(action) -> (obs, reward, terminated, truncated, info).

Observation: the model's sensors (mjData.sensordata: ankle force/torque,
IMU gyro, accelerometer and orientation, every joint's angle and velocity),
float64.
Action: the joint targets [rad], one per actuator in actuator order (the
linkage joints' hinge angles too; a PD per joint, the `stand` controller's
gains, turns them into motor torques at every physics step), clipped to
each joint's range. Reward and termination: see KubirEnv. docs/PYTHON.md.
"""

import numpy as np


class Box:
    """A box of float64 vectors (gymnasium.spaces.Box's habits: shape,
    dtype, low, high, sample(), contains())."""

    def __init__(self, low, high, seed=None):
        self.low = np.asarray(low, dtype=np.float64)
        self.high = np.asarray(high, dtype=np.float64)
        if self.low.shape != self.high.shape:
            raise ValueError("Box: low and high differ in shape")
        self.shape = self.low.shape
        self.dtype = np.dtype(np.float64)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        """Uniform in the box where it is bounded, standard normal where
        it is not."""
        lo = np.where(np.isfinite(self.low), self.low, -1.0)
        hi = np.where(np.isfinite(self.high), self.high, 1.0)
        x = self._rng.uniform(lo, hi)
        free = ~(np.isfinite(self.low) & np.isfinite(self.high))
        x[free] = self._rng.standard_normal(int(free.sum()))
        return x

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.issubdtype(x.dtype, np.number)
                and bool(np.all(x >= self.low) and np.all(x <= self.high)))

    def __repr__(self):
        return f"Box({self.shape}, float64)"


class KubirEnv:
    """KUBIR standing (or walking) under joint-target control.

    reset(seed=None) -> (obs, info); step(action) -> (obs, reward,
    terminated, truncated, info). One step() is `control_period` seconds of
    simulation (a whole number of physics steps) with the targets held.

    reward = 1 (alive) - `drift_weight` * |pelvis (x, y) - its start|
             - `effort_weight` * mean((action - start pose)^2)
    terminated: the robot fell (the runner's test: pelvis below the
    scenario's fall height or a body other than a foot on the ground);
    truncated: `episode_time` seconds simulated.
    The scenario's pushes act as in a run (push_standing_forward: a push).
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario="stand", control_period=0.01,
                 episode_time=5.0, drift_weight=1.0, effort_weight=0.1):
        from . import Sim  # the package's (kubir/__init__.py imports this)
        self.sim = Sim(scenario, controller="targets")
        dt = self.sim.timestep
        self.frame_skip = int(round(control_period / dt))
        if self.frame_skip < 1 or abs(self.frame_skip * dt -
                                      control_period) > 1e-9:
            raise ValueError(f"KubirEnv: control_period {control_period} s is"
                             f" not a whole number of timesteps ({dt} s)")
        if not episode_time > 0:
            raise ValueError(f"KubirEnv: episode_time {episode_time} s must "
                             "be positive")
        self.control_period = self.frame_skip * dt
        self.episode_time = float(episode_time)
        self.drift_weight = float(drift_weight)
        self.effort_weight = float(effort_weight)
        n = len(self.sim.sensordata)
        self.observation_space = Box(np.full(n, -np.inf), np.full(n, np.inf))
        r = self.sim.target_range
        self.action_space = Box(r[:, 0], r[:, 1])
        self._done = True
        self._start_xy = None
        self._start_targets = None

    def _obs(self):
        return np.array(self.sim.sensordata)  # a copy: the next step moves it

    def _info(self):
        return {"time": self.sim.time, "fell": self.sim.fell,
                "fall_reason": self.sim.fall_reason}

    def reset(self, seed=None, options=None):
        if seed is not None:
            if isinstance(seed, bool) or not isinstance(seed, (int,
                                                               np.integer)):
                raise TypeError(f"KubirEnv.reset: seed must be an int, got "
                                f"{seed!r}")
            if seed < 0:
                raise ValueError(f"KubirEnv.reset: seed {seed} must be >= 0")
            self.action_space.seed(int(seed))
            self.sim.reset(int(seed))
        else:
            self.sim.reset()
        self._start_xy = np.array(self.sim.qpos[:2])
        self._start_targets = np.array(self.sim.targets)
        self._done = False
        return self._obs(), self._info()

    def step(self, action):
        if self._done:
            raise RuntimeError("KubirEnv.step: the episode has ended (or "
                               "never started): call reset()")
        try:
            a = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError):
            raise TypeError("KubirEnv.step: action must be an array of "
                            f"numbers, got {action!r}") from None
        if a.shape != self.action_space.shape:
            raise ValueError(f"KubirEnv.step: action has shape {a.shape}, "
                             f"expected {self.action_space.shape} (one joint"
                             " target per actuator)")
        bad = np.flatnonzero(~np.isfinite(a))
        if bad.size:
            raise ValueError(f"KubirEnv.step: action[{bad[0]}] is "
                             f"{a[bad[0]]} ({self.sim.actuator_names[bad[0]]}"
                             "): expected a finite joint angle")
        a = np.clip(a, self.action_space.low, self.action_space.high)
        self.sim.targets[:] = a
        self.sim.step(self.frame_skip)
        drift = float(np.linalg.norm(self.sim.qpos[:2] - self._start_xy))
        effort = float(np.mean((a - self._start_targets) ** 2))
        terminated = self.sim.fell
        truncated = (not terminated and self.sim.time >=
                     self.episode_time - 0.5 * self.sim.timestep)
        reward = (0.0 if terminated else 1.0) - self.drift_weight * drift - \
            self.effort_weight * effort
        self._done = terminated or truncated
        return self._obs(), reward, terminated, truncated, self._info()

    def close(self):
        pass
