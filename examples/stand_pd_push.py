#!/usr/bin/python3
"""A standing PD controller written in Python, pushed: every actuator
holds the initial pose's servoed coordinate (the screw length of a linkage
joint, the angle of a direct joint) with the gains of the C++ `stand`
controller (controllers/pd_hold.h), run by kubir.Sim at every physics step
in place of the scenario's controller. The scenario is
push_standing_forward_ideal with a smaller push (`--impulse`, N s on the trunk
along +x at 1 s); the log (time, pelvis x and z, largest |ctrl|) is written
as CSV.

usage: PYTHONPATH=build/python /usr/bin/python3 examples/stand_pd_push.py
           [LOG.csv] [--impulse NS] [--duration S]
"""

import argparse

import numpy as np

import kubir

# pd_hold.h's default gains: screws in motor N m per metre (per m/s), the
# direct joints' as joint stiffness (N m per rad, per rad/s) over the gear
GAINS = {"screw": (400.0, 10.0), "leg": (3000.0, 60.0), "arm": (60.0, 2.0),
         "head": (5.0, 0.2)}
ARM = ("armpit", "shoulder", "elbow", "wrist", "hand")
LOG_PERIOD = 0.005  # [s] as the scenario's log


def group(name, linkage):
    if linkage:
        return "screw"
    if "neck" in name or "eye" in name:
        return "head"
    return "arm" if any(a in name for a in ARM) else "leg"


class StandPd:
    """ctrl = kp (x_ref - x) - kd x' on every actuator's servoed
    coordinate, x_ref the pose at t = 0, clamped to the ctrlrange."""

    def __init__(self):
        self.x_ref = None

    def setup(self, sim):
        link, gear = sim.linkage, np.array(sim.gear)
        kp, kd = np.array([GAINS[group(n, l)] for n, l in
                           zip(sim.actuator_names, link)]).T
        direct = ~np.array(link)
        kp[direct] /= gear[direct]
        kd[direct] /= gear[direct]
        self.kp, self.kd = kp, kd
        self.x_adr = np.array(sim.servo_qpos_adr)
        self.v_adr = np.array(sim.servo_dof_adr)
        self.lo, self.hi = sim.ctrl_range.T
        self.x_ref = sim.qpos[self.x_adr].copy()

    def __call__(self, sim):
        if self.x_ref is None or sim.time == 0:
            self.setup(sim)
        x = sim.qpos[self.x_adr]
        v = sim.qvel[self.v_adr]
        sim.ctrl[:] = np.clip(self.kp * (self.x_ref - x) - self.kd * v,
                              self.lo, self.hi)


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("log", nargs="?", default="stand_pd_push.csv")
    ap.add_argument("--impulse", type=float, default=15.0)
    ap.add_argument("--duration", type=float, default=3.0)
    a = ap.parse_args(argv)

    sim = kubir.Sim("push_standing_forward_ideal", controller=StandPd(),
                    overrides={"disturbances[0].impulse": [a.impulse, 0, 0],
                               "disturbances[0].start": 1.0})
    every = int(round(LOG_PERIOD / sim.timestep))
    rows = []
    while sim.time < a.duration - 0.5 * sim.timestep and not sim.fell:
        q = sim.qpos
        rows.append((sim.time, q[0], q[2], np.abs(sim.ctrl).max()))
        sim.step(every)
    log = np.array(rows)
    np.savetxt(a.log, log, delimiter=",", header="time,pelvis_x,pelvis_z,"
               "max_abs_ctrl", comments="", fmt="%.9g")
    before = log[log[:, 0] < 1.0, 1]
    peak = np.abs(log[:, 1] - before[-1]).max()
    print(f"stand_pd_push: {a.impulse} N s at 1 s; "
          f"{'FELL (' + sim.fall_reason + ')' if sim.fell else 'standing'} "
          f"at t = {sim.time:.3f} s; pelvis x moved up to {peak * 100:.2f} cm "
          f"after the push, {(log[-1, 1] - before[-1]) * 100:.2f} cm at the "
          f"end -> {a.log}")
    return {"log": log, "fell": sim.fell, "peak": peak}


if __name__ == "__main__":
    main()
