#!/usr/bin/python3
"""kubir.run against `kubir run`: the md5 of both logs and the steps per
second of both (the summaries' sim_steps_per_s, the stepping loop's own
clock), alternated over REPEATS runs, medians and their ratio; then what a
Python controller costs per physics step in kubir.Sim. docs/PYTHON.md.

usage: PYTHONPATH=build/python /usr/bin/python3 scripts/python-bench.py
           [SCENARIO] [--repeats N] [--duration S] [--sim-steps N]
"""

import argparse
import hashlib
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import kubir

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def md5(path):
    with open(path, "rb") as f:
        return hashlib.md5(f.read()).hexdigest()


def cpu(who):
    r = resource.getrusage(who)
    return r.ru_utime + r.ru_stime


def cli_run(exe, scenario, out, duration):
    """(steps/s of the stepping loop's wall clock, steps per CPU second of
    the whole process)"""
    cmd = [exe, "run", scenario, "--out", out]
    if duration:
        cmd += ["--duration", str(duration)]
    c0 = cpu(resource.RUSAGE_CHILDREN)
    subprocess.run(cmd, check=True, cwd=ROOT, stderr=subprocess.DEVNULL)
    c = cpu(resource.RUSAGE_CHILDREN) - c0
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return s["sim_steps_per_s"], s["steps"] / c


def py_run(scenario, out, duration):
    c0 = cpu(resource.RUSAGE_SELF)
    r = kubir.run(scenario, out=out, duration=duration)
    c = cpu(resource.RUSAGE_SELF) - c0
    return r.summary["sim_steps_per_s"], r.summary["steps"] / c


def per_step_us(sim, steps):
    """CPU time per physics step [us] (this process's: the machine's other
    load shows less than in the wall clock)"""
    t = time.process_time()
    sim.step(steps)
    return (time.process_time() - t) / steps * 1e6


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario", nargs="?", default="walk_fast_ideal")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--sim-steps", type=int, default=3000)
    ap.add_argument("--kubir", default=os.path.join(ROOT, "build", "kubir"))
    a = ap.parse_args()

    cli, py = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(a.repeats):
            cli.append(cli_run(a.kubir, a.scenario, f"{tmp}/cli", a.duration))
            py.append(py_run(a.scenario, f"{tmp}/py", a.duration))
        same = md5(f"{tmp}/cli/log.csv") == md5(f"{tmp}/py/log.csv")
        print(f"{a.scenario}: log.csv md5 kubir run {md5(f'{tmp}/cli/log.csv')}"
              f", kubir.run {md5(f'{tmp}/py/log.csv')}: "
              f"{'identical' if same else 'DIFFERENT'}")
    # the wall clock is the summaries' (the stepping loop); CPU time is the
    # whole process's or call's (model load included) and is what a shared
    # machine disturbs least
    for i, what in ((0, "steps/s, stepping loop wall clock"),
                    (1, "steps per CPU second, whole run")):
        c = statistics.median(v[i] for v in cli)
        p = statistics.median(v[i] for v in py)
        print(f"{what} (median of {a.repeats}): kubir run {c:.0f}, "
              f"kubir.run {p:.0f}, ratio {p / c:.3f}")
        print("  kubir run:", " ".join(f"{v[i]:.0f}" for v in cli))
        print("  kubir.run:", " ".join(f"{v[i]:.0f}" for v in py))

    # a Python controller's cost per physics step (stand): the scenario's
    # C++ PD hold, the built-in 'targets' PD, a Python callable doing
    # nothing, and the same PD as the C++ one written in numpy
    # (examples/stand_pd_push.py), alternated, medians
    sys.path.insert(0, os.path.join(ROOT, "examples"))
    from stand_pd_push import StandPd
    kinds = {"C++ stand controller": lambda: kubir.Sim("stand"),
             "'targets' PD": lambda: kubir.Sim("stand", controller="targets"),
             "Python no-op callable": lambda: kubir.Sim(
                 "stand", controller=lambda s: None),
             "Python numpy PD (StandPd)": lambda: kubir.Sim(
                 "stand", controller=StandPd())}
    us = {k: [] for k in kinds}
    for _ in range(a.repeats):
        for k, make in kinds.items():
            us[k].append(per_step_us(make(), a.sim_steps))
    base = statistics.median(us["C++ stand controller"])
    print(f"kubir.Sim, CPU us per physics step (stand, {a.sim_steps} steps, "
          f"median of {a.repeats}):")
    for k, v in us.items():
        m = statistics.median(v)
        print(f"  {k:28s} {m:7.1f} us  (+{m - base:5.1f} us)")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
