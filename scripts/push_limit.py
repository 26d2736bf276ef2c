#!/usr/bin/env python3
"""The largest push impulse the robot recovers, by bisection (docs/WALKING.md,
"Push recovery").

  scripts/push_limit.py standing --out DIR [--jobs 2] [--set PATH=VALUE ...]
  scripts/push_limit.py walk --out DIR [--jobs 2] [--set PATH=VALUE ...]
  scripts/push_limit.py walk --out DIR --check 40,30 [...]   # one impulse
  scripts/push_limit.py walk --base FILE --stride-start T --stride S --out DIR [...]

`standing` pushes scenarios/push_limit/standing.yaml at 4.0 s, `walk` pushes
scenarios/push_limit/walk.yaml at each of 10 phases of one stride (every
0.16 s from 7.7 s); each 0.2 s on the trunk along +x, -x, +y, -y. `walk` takes another base with
`--base FILE` (a scenario with disturbances[0], a push, as walk.yaml's) and
its stride with `--stride-start T` (a double support's start mid-walk, plan
time [s]) and `--stride S` (two steps [s]): the 10 phases are every S/10
from T; the defaults are walk.yaml and its 7.7 s and 1.6 s. Per cell
the impulse is bisected over whole N s in [0, --max]: every round is one
`kubir sweep` (zip mode, one point per open cell) in DIR/round_NN, so the
runs are ordinary run folders and `--slurm --wait` (after `--`) works as for
any sweep. A push is recovered when the run ends without a fall. The table
goes to DIR/limits.csv (direction, phase, start, largest recovered impulse,
smallest impulse that fell) and to stdout. The bisection assumes that a push
recovered implies every smaller one in the same direction is: the script
checks nothing between its samples. `--check X,Y` instead runs one round:
X N s along +-x and Y N s along +-y in every cell (recovered or not).

A sweep runs the `kubir` it is given for every point: to go on building
while it runs, copy build/kubir and build/plugins/walk.so (renamed, e.g.
walk_m.so) to a folder and pass `--kubir FOLDER/kubir --set
controller.name=walk_m` with KUBIR_PLUGIN_PATH=FOLDER.
"""
import argparse
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
DIRECTIONS = {"+x": (1, 0), "-x": (-1, 0), "+y": (0, 1), "-y": (0, -1)}
# the walk base's stride: step 8's double support starts at 7.7 s (plan
# time), two steps of 0.8 s
STRIDE_START = 7.7
STRIDE = 1.6
PHASES = 10
STANDING_START = 4.0


def cells(mode, stride_start=STRIDE_START, stride=STRIDE):
    out = []
    for d in DIRECTIONS:
        if mode == "standing":
            out.append((d, -1, STANDING_START))
        else:
            for k in range(PHASES):
                start = round(stride_start + k * stride / PHASES, 6)
                out.append((d, k, start))
    return out


def write_sweep(path, base, points, sets):
    """points: [(direction, impulse, start)]"""
    with open(path, "w") as f:
        f.write("# written by scripts/push_limit.py\n")
        f.write("name: %s\n" % os.path.splitext(os.path.basename(path))[0])
        f.write("base: %s\n" % base)
        f.write("mode: zip\n")
        if sets:
            f.write("set:\n")
            for k, v in sets:
                f.write("  %s: %s\n" % (k, v))
        f.write("axes:\n")
        f.write("  - path: disturbances[0].impulse\n    values: [")
        vals = []
        for d, j, _ in points:
            ux, uy = DIRECTIONS[d]
            vals.append("[%d, %d, 0]" % (ux * j, uy * j))
        f.write(", ".join(vals) + "]\n")
        f.write("  - path: disturbances[0].start\n    values: [")
        f.write(", ".join(repr(s) for _, _, s in points) + "]\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mode", choices=["standing", "walk"])
    ap.add_argument("--out", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--max", type=int, default=128,
                    help="upper end of the search [N s]")
    ap.add_argument("--set", action="append", default=[],
                    help="PATH=VALUE applied to every run (sweep `set`)")
    ap.add_argument("--dirs", default="+x,-x,+y,-y")
    ap.add_argument("--phases", default="",
                    help="walk: comma-separated phase indices (default all)")
    ap.add_argument("--check", default="",
                    help="X,Y: one round at X N s (x) and Y N s (y)")
    ap.add_argument("--base", default="",
                    help="walk: the scenario pushed (default "
                    "scenarios/push_limit/walk.yaml)")
    ap.add_argument("--stride-start", type=float, default=STRIDE_START,
                    help="walk: the pushed stride's start [s] (plan time)")
    ap.add_argument("--stride", type=float, default=STRIDE,
                    help="walk: the pushed stride's length [s] (two steps)")
    ap.add_argument("--kubir", default=os.path.join(SOURCE, "build", "kubir"))
    ap.add_argument("sweep_args", nargs="*",
                    help="after --: more `kubir sweep` options")
    a = ap.parse_args()
    sets = []
    for s in a.set:
        if "=" not in s:
            sys.exit("push_limit.py: --set '%s': expected PATH=VALUE" % s)
        k, v = s.split("=", 1)
        sets.append((k, v))
    dirs = a.dirs.split(",")
    for d in dirs:
        if d not in DIRECTIONS:
            sys.exit("push_limit.py: --dirs: unknown direction '%s'" % d)
    phases = None
    if a.phases:
        phases = [int(x) for x in a.phases.split(",")]
    if a.mode == "standing" and (a.base or a.stride_start != STRIDE_START
                                 or a.stride != STRIDE):
        sys.exit("push_limit.py: --base, --stride-start and --stride are "
                 "walk options")
    if a.stride <= 0:
        sys.exit("push_limit.py: --stride %g: expected > 0 [s]" % a.stride)
    base = os.path.join(SOURCE, "scenarios", "push_limit", a.mode + ".yaml")
    if a.base:
        base = os.path.abspath(a.base)
        if not os.path.isfile(base):
            sys.exit("push_limit.py: --base %s: no such file" % a.base)
    os.makedirs(a.out, exist_ok=True)
    todo = [c for c in cells(a.mode, a.stride_start, a.stride)
            if c[0] in dirs and (phases is None or c[1] in phases)]
    lo = {c: 0 for c in todo}      # recovered (0: no push)
    hi = {c: a.max + 1 for c in todo}  # fell (max + 1: not seen)
    fall_time = {c: "" for c in todo}
    check = None
    if a.check:
        cx, cy = (int(v) for v in a.check.split(","))
        check = {c: (cx if c[0] in ("+x", "-x") else cy) for c in todo}
    rnd = 0
    while True:
        open_cells = [c for c in todo if hi[c] - lo[c] > 1]
        if check is not None and rnd == 1:
            break
        if not open_cells:
            break
        if check is not None:
            points = [(c[0], check[c], c[2]) for c in open_cells]
        else:
            points = [(c[0], (lo[c] + hi[c]) // 2, c[2]) for c in open_cells]
        name = os.path.join(a.out, "round_%02d" % rnd)
        write_sweep(name + ".yaml", base, points, sets)
        cmd = ["nice", a.kubir, "sweep", name + ".yaml", "--out", name,
               "--jobs", str(a.jobs)] + a.sweep_args
        r = subprocess.run(cmd, stdin=subprocess.DEVNULL,
                           stdout=subprocess.DEVNULL)
        if r.returncode != 0:
            sys.exit("push_limit.py: %s failed (exit %d); see %s" %
                     (" ".join(cmd), r.returncode, name))
        with open(os.path.join(name, "sweep.csv")) as f:
            rows = list(csv.DictReader(f))
        if len(rows) != len(open_cells):
            sys.exit("push_limit.py: %s/sweep.csv has %d rows, expected %d" %
                     (name, len(rows), len(open_cells)))
        for c, p, row in zip(open_cells, points, rows):
            if row["status"] != "completed":
                sys.exit("push_limit.py: %s point %s: %s" %
                         (name, row["index"], row["status"]))
            if row["fell"] == "true":
                hi[c] = p[1]
                fall_time[c] = row["fall_time_s"]
            else:
                lo[c] = p[1]
        rnd += 1
    table = os.path.join(a.out, "limits.csv")
    with open(table + ".partial", "w") as f:
        w = csv.writer(f)
        if check is not None:
            w.writerow(["direction", "phase", "start_s", "impulse_Ns",
                        "recovered", "fall_time_s"])
            for c in todo:
                w.writerow([c[0], c[1], c[2], check[c],
                            "yes" if lo[c] == check[c] else "no",
                            fall_time[c]])
        else:
            w.writerow(["direction", "phase", "start_s", "recovered_Ns",
                        "fell_Ns", "fall_time_s"])
            for c in todo:
                w.writerow([c[0], c[1], c[2], lo[c],
                            hi[c] if hi[c] <= a.max else "", fall_time[c]])
    os.replace(table + ".partial", table)
    with open(table) as f:
        sys.stdout.write(f.read())


if __name__ == "__main__":
    main()
