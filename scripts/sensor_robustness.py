#!/usr/bin/env python3
"""The walk against its sensors' realism (docs/WALKING.md, "Sensor
robustness"): walk_forward_ideal, walk_fast_ideal and push_walk_ideal (the
ideal-drive variants the measurements were made on), each with one setting of
the scenario's `sensors` block changed at a time (scenarios/README.md,
"Sensors"):

  - F/T force noise 0 / 2 / 5 / 10 N (per component, both ankles),
  - latency 1 / 2 / 5 / 10 steps (1 ms each; every sensor group),
  - control rate 1000 / 500 / 200 Hz (the controller's ctrl held between
    its ticks).

  scripts/sensor_robustness.py --out DIR [--kubir build/kubir] [--jobs 2]
                               [--seed N] [--scenarios a,b]
                               [--noise 0,2,5,10] [--latency 1,2,5,10]
                               [--rate 1000,500,200]

Each run is an ordinary `kubir run` of a copy of the shipped scenario file
with a `sensors:` block appended (DIR/<scenario>/<setting>.yaml, its run
folder beside it). The table (fell or not, the model ZMP >= 1 cm inside for
the share of the planned single support, summary.json's
zmp_inside_planned_single_support_fraction, and the distance) goes to
DIR/robustness.csv and, as Markdown, to stdout. Same seed, same table.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
SCENARIOS = ["walk_forward_ideal", "walk_fast_ideal", "push_walk_ideal"]
GROUPS = ("force_torque", "imu", "encoders", "currents")


def settings(noise, latency, rate):
    """(axis, value, the sensors block; "" the default run, None: the
    default again, not run twice)"""
    out = []
    first = True
    for axis, values, block in (
            ("F/T noise [N]", noise,
             lambda v: "  force_torque: {force_noise: %s}\n" % v),
            ("latency [ms]", latency,
             lambda v: "".join("  %s: {latency_steps: %s}\n" % (g, v)
                               for g in GROUPS)),
            ("control rate [Hz]", rate,
             lambda v: "  control_rate: %s\n" % v)):
        default = {"F/T noise [N]": "0", "latency [ms]": "1",
                   "control rate [Hz]": "1000"}[axis]
        for v in values:
            if v == default:
                out.append((axis, v, "" if first else None))
                first = False
            else:
                out.append((axis, v, block(v)))
    return out


def key_of(axis, value):
    """the run's file name: ft_5, latency_10, control_200"""
    return (axis.split(" ")[0].replace("/", "") + "_" + value).lower()


def run_one(kubir, out, scenario, key, block, seed):
    """writes the scenario copy, runs it; returns summary.json's figures"""
    src = os.path.join(SOURCE, "scenarios", scenario + ".yaml")
    with open(src) as f:
        text = f.read()
    folder = os.path.join(out, scenario)
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, key + ".yaml")
    lines = text.rstrip("\n").split("\n")
    if seed is not None:
        # the file's own top-level seed replaced (a second one is an error)
        lines = [l for l in lines if not l.startswith("seed:")]
        lines.append("seed: %d" % seed)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
        if block:
            f.write("sensors:\n" + block)
    run_dir = os.path.join(folder, key)
    r = subprocess.run([kubir, "run", path, "--out", run_dir],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True)
    if r.returncode != 0:
        sys.exit("%s %s: kubir run failed:\n%s" % (scenario, key, r.stdout))
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    return {
        "fell": ("fell %.2f s" % s["fall_time"]) if s["fell"] else "no",
        "zmp": s.get("zmp_inside_planned_single_support_fraction", -1),
        "distance": s["distance_forward_m"],
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--kubir", default=os.path.join(SOURCE, "build", "kubir"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=None,
                    help="replaces the scenarios' own seed (the noise's)")
    ap.add_argument("--scenarios", default=",".join(SCENARIOS))
    ap.add_argument("--noise", default="0,2,5,10", help="F/T force noise [N]")
    ap.add_argument("--latency", default="1,2,5,10",
                    help="latency [steps: ms at 1 kHz], every sensor group")
    ap.add_argument("--rate", default="1000,500,200",
                    help="control rate [Hz], dividing 1000")
    a = ap.parse_args()
    scenarios = a.scenarios.split(",")
    table = settings(a.noise.split(","), a.latency.split(","),
                     a.rate.split(","))
    jobs = []
    for sc in scenarios:
        for axis, value, block in table:
            if block is None:
                continue  # the default: the first row's run
            key = key_of(axis, value)
            jobs.append((sc, axis, value, key, block))
    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        futures = {(j[0], j[3]): pool.submit(run_one, a.kubir, a.out, j[0],
                                             j[3], j[4], a.seed)
                   for j in jobs}
        results = {k: f.result() for k, f in futures.items()}
    rows = []
    default_key = next(key_of(ax, v) for ax, v, b in table if b == "")
    for axis, value, block in table:
        row = [axis, value]
        for sc in scenarios:
            key = default_key if block is None else key_of(axis, value)
            r = results[(sc, key)]
            row += [r["fell"], "%.3f" % r["zmp"], "%.3f" % r["distance"]]
        rows.append(row)
    head = ["setting", "value"]
    for sc in scenarios:
        head += [sc + " fell", sc + " ZMP inside planned SS", sc + " distance m"]
    with open(os.path.join(a.out, "robustness.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(head)
        w.writerows(rows)
    print("| setting | " + " | ".join(
        "%s: fell / ZMP inside / distance" % sc for sc in scenarios) + " |")
    print("|---|" + "---|" * len(scenarios))
    for row in rows:
        cells = [" / ".join(row[2 + 3 * i:5 + 3 * i])
                 for i in range(len(scenarios))]
        print("| %s %s | %s |" % (row[0], row[1], " | ".join(cells)))


if __name__ == "__main__":
    main()
