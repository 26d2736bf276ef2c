#!/usr/bin/env python3
"""What KUBIR can do: the capability table's measurements (docs/CAPABILITIES.md).

  scripts/capability.py walk    --out DIR [common options] [--lengths 0.05,0.1,0.15,0.2]
                                [--scales 0.5:8] [--steps 8]
  scripts/capability.py thermal --out DIR --length L --scale S [--minutes 10] [common options]
  scripts/capability.py stairs  --out DIR --way up|down [--max 0.30] [--scale S] [common options]
  scripts/capability.py slope   --out DIR --way up|down [--max 30] [--scale S] [common options]
  scripts/capability.py turn    --out DIR [--turn-deg 15] [--scales 0.5:8] [common options]
  scripts/capability.py cot     DIR      (a `walk` folder: cost of transport against cruise speed)
  scripts/capability.py check   ROWS --out DIR [--long] [--only NAME]  (the table's rows hold:
                                scenarios/capability/rows.yaml, each row at its recorded figure)
  scripts/capability.py report  DIR      (a `walk` folder: DIR/report.html, the fastest walk per
                                design against the lead, the table, the best design's knee)
  scripts/capability.py heat    DIR [--csv FILE]  (a `walk` folder, read only: per design the
                                heat at its fastest sustained walk's cruise)

Common options: --drives dc_motor|ideal (default dc_motor), --drive GROUP.KEY=VALUE
(drive_overrides, e.g. knee.screw_lead=0.004, knee.motor=RE50_578296), --set PATH=VALUE
(any sweep `set`), --base SCENARIO, --rounds N, --jobs N, --kubir PATH, and after `--` more
`kubir sweep` options (`--slurm --wait`). Push recovery is scripts/push_limit.py's
(with `--set drives=dc_motor`).

Every search is a bisection of one parameter per cell over [easy, hard]: round 0 runs both
ends, each later round the middle of every open cell (geometric for time scales), one
`kubir sweep` (zip mode, one point per open cell) per round in DIR/round_NN, so each run is
an ordinary run folder. The bisection assumes the outcome is monotone in the parameter (a
slower walk, a lower stair is no harder); it checks nothing between its samples.

`walk`: per step length L (a cell) the time scale s of the base's single- and
double-support times (the step time) is bisected for the smallest s whose walk is
*sustained*: the run completed without a fall, the pelvis went at least 90 % of the
planned steps x L, the model ZMP was >= 1 cm inside the support polygon for >= 98 % of
the planned single support (docs/WALKING.md's criterion), and no winding reached its
maximum. Its cruise speed is measured from the log, not the plan: pelvis x between the
third and the second-to-last lift-off (whole steps, the start and the closing step left
out) over the time between them. DIR/walk.csv has every run, DIR/walk_limits.csv the
fastest sustained walk per step length with what stopped the next faster one.
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
GRAVITY = 9.81
# the walk scenarios' ZMP criterion (docs/WALKING.md): share of the planned
# single support with the model ZMP >= 1 cm inside the support polygon
ZMP_INSIDE_MIN = 0.98
# a completed walk: the pelvis went at least this share of the plan (the
# walks of docs/WALKING.md end within 3 % of theirs; a walk that stalls or
# shuffles falls short by far more)
DISTANCE_MIN_SHARE = 0.9
# a turn in place is complete when the soles turned this share of the plan
TURN_MIN_SHARE = 0.95
# a stair or slope climbed: the soles' height change within this of the plan
# [m] (the sole's 1 cm plate and the landing's placement)
HEIGHT_TOLERANCE = 0.03
# time after the walk's last planned step before the run ends [s]: the
# closing step and standing still again
SETTLE_TIME = 3.0
# single supports from the contacts: a landing foot's bounces (double
# contact shorter than MERGE_GAP) do not end one, and one shorter than
# MIN_SINGLE_SUPPORT is a bounce itself [s] (the walks' swings last >= 0.45 s)
MERGE_GAP = 0.15
MIN_SINGLE_SUPPORT = 0.15
# the cruise leaves out this many lift-offs at the start and at the end
CRUISE_SKIP_START = 2
CRUISE_SKIP_END = 1
GAIT = "controller.params.gait."
# a fallen walk's last seconds are the fall, not the walk [s]
FALL_MARGIN = 5.0
# the walk controller's largest `gait.steps`
MAX_WALK_STEPS = 1000
# the drive model's ambient [C] and copper's resistance coefficient [1/K]
# (model/README.md "Drives", MOTORS.md §6)
AMBIENT = 25.0
COPPER_ALPHA = 0.0039
# how far [min] a winding is extrapolated towards its maximum (`thermal`,
# the design tables' heat at the cruise): past it, "> HORIZON"
HEAT_HORIZON_MIN = 120
# the leg-pitch drives: a drive_overrides group's joint kinds, and the
# model's motor of each (scripts/gen_model.py DRIVE), for the added mass
GROUP_KINDS = {"knee": ("knee",), "thigh": ("thigh",), "ankle_pitch": ("ankle_pitch",),
               "screw": ("thigh", "knee", "ankle_pitch")}
MODEL_MOTOR = {"thigh": "RE35_273752", "knee": "RE40_148867", "ankle_pitch": "RE40_148867"}


# ------------------------------------------------------------------ bisection
class Cell:
    """One bisection: the largest value towards `hard` whose run is ok.

    `easy` is the end expected ok (a slow walk, a low stair), `hard` the end
    expected not; `tol` the resolution, relative when `log` (a time scale),
    else absolute."""

    def __init__(self, key, easy, hard, tol, log=False):
        self.key, self.easy, self.hard, self.tol, self.log = key, easy, hard, tol, log
        self.good = None  # the hardest value found ok
        self.bad = None  # the easiest value found not ok
        self.results = {}  # value -> (ok, info)

    def harder(self, a, b):
        """a is nearer the hard end than b"""
        return (a - b) * (1 if self.hard > self.easy else -1) > 0

    def record(self, value, ok, info):
        self.results[value] = (ok, info)
        if ok and (self.good is None or self.harder(value, self.good)):
            self.good = value
        if not ok and (self.bad is None or self.harder(self.bad, value)):
            self.bad = value

    def closed(self):
        if self.log:
            return abs(math.log(self.bad / self.good)) <= math.log1p(self.tol)
        return abs(self.bad - self.good) <= self.tol

    def next_value(self):
        """the value to run next, or None when the cell is done"""
        if not self.results:
            return self.easy
        if len(self.results) == 1 and self.good is not None:
            return self.hard
        if self.good is None or self.bad is None or self.closed():
            return None
        if self.log:
            return round(math.sqrt(self.good * self.bad), 6)
        return round(0.5 * (self.good + self.bad), 6)

    def verdict(self):
        if self.good is None:
            return "none ok (easy end %g not ok)" % self.easy
        if self.bad is None and self.hard not in self.results:
            return "ok at %.7g; the rounds ended before the hard end %g" % (self.good, self.hard)
        if self.bad is None:
            return "ok up to the hard end %g (the limit lies past it)" % self.hard
        if self.harder(self.good, self.bad):
            return "not monotone: %g ok, %g not" % (self.good, self.bad)
        return "limit between %.7g (ok) and %.7g (not)" % (self.good, self.bad)


def search(cells, run_round, rounds):
    """Bisect every cell; run_round([(cell, value)]) -> [(ok, info)], one
    call per round with every open cell's next value. Returns the rounds run."""
    for r in range(rounds):
        todo = [(c, c.next_value()) for c in cells]
        todo = [(c, v) for c, v in todo if v is not None]
        if not todo:
            return r
        for (c, v), (ok, info) in zip(todo, run_round(r, todo)):
            c.record(v, ok, info)
    return rounds


# ------------------------------------------------------------- reading runs
def read_log(path, extra=()):
    """the log's time, pelvis x and yaw, contacts, and the columns whose
    names end in one of `extra` (a dict name -> list)"""
    cols = {}
    with open(path, newline="") as f:
        r = csv.reader(f)
        head = next(r)
        want = {n: i for i, n in enumerate(head)
                if n in ("time", "qpos_0", "qpos_3", "qpos_6", "left_contact", "right_contact")
                or any(n.endswith(e) for e in extra)}
        for n in want:
            cols[n] = []
        for row in r:
            for n, i in want.items():
                cols[n].append(float(row[i]))
    return cols


def lift_offs(log):
    """row indices where a single support begins: the contacts' one-foot
    spans, joined across double-contact gaps shorter than MERGE_GAP (a
    landing foot's bounces), kept when at least MIN_SINGLE_SUPPORT long"""
    t = log["time"]
    one = [lc + rc == 1 for lc, rc in zip(log["left_contact"], log["right_contact"])]
    spans = []  # [first row, last row] of one-foot contact
    for i, o in enumerate(one):
        if not o:
            continue
        if spans and spans[-1][1] == i - 1:
            spans[-1][1] = i
        elif spans and t[i] - t[spans[-1][1]] < MERGE_GAP:
            spans[-1][1] = i
        else:
            spans.append([i, i])
    return [a for a, b in spans if t[b] - t[a] >= MIN_SINGLE_SUPPORT]


def yaw(log, i):
    """the pelvis heading [rad] at row i (free joint quaternion w, z; the
    trunk stays near upright, so yaw = 2 atan2(z, w))"""
    return 2 * math.atan2(log["qpos_6"][i], log["qpos_3"][i])


def cruise(log):
    """(t0, t1, i0, i1) of the cruise, or None: whole steps from the third to
    the second-to-last lift-off"""
    lo = lift_offs(log)
    if len(lo) < CRUISE_SKIP_START + CRUISE_SKIP_END + 2:
        return None
    i0, i1 = lo[CRUISE_SKIP_START], lo[-1 - CRUISE_SKIP_END]
    return log["time"][i0], log["time"][i1], i0, i1


def total_mass(summary):
    """m from the run's own cost of transport E / (m g |d|), else 92 kg"""
    run = summary.get("drives", {}).get("run") or {}
    cot, d = run.get("cost_of_transport"), abs(summary.get("distance_forward_m") or 0)
    if cot:
        return run["electrical_energy_j"] / (cot * GRAVITY * d)
    return 92.0


def drive_figures(summary):
    """the joints most at their limits: (joint, share) at the voltage line,
    at the current limit, and (joint, temperature, margin) the hottest"""
    joints = summary.get("drives", {}).get("joints") or {}
    if not joints:
        return None
    volt = max(joints.items(), key=lambda kv: kv[1].get("voltage_limit_fraction", 0))
    cur = max(joints.items(), key=lambda kv: kv[1].get("current_limit_fraction", 0))
    hot = max(joints.items(), key=lambda kv: kv[1].get("peak_winding_temp_c", -1e9))
    least = min(joints.items(), key=lambda kv: kv[1].get("winding_temp_margin_c", 1e9))
    return {
        "voltage": (volt[0], volt[1].get("voltage_limit_fraction", 0)),
        "current": (cur[0], cur[1].get("current_limit_fraction", 0)),
        "hottest": (hot[0], hot[1].get("peak_winding_temp_c")),
        "least_margin": (least[0], least[1].get("peak_winding_temp_c"),
                         least[1].get("winding_temp_margin_c")),
        "first_limit": summary["drives"].get("run", {}).get("first_limit"),
    }


def common_faults(summary):
    """what makes any run not ok: failed, fell, a winding at its maximum"""
    if summary.get("status") != "completed":
        return "run %s: %s" % (summary.get("status"), summary.get("error", ""))
    if summary.get("fell"):
        return "fell %.2f s (%s)" % (summary["fall_time"], summary.get("fall_reason", ""))
    f = drive_figures(summary)
    if f and f["least_margin"][2] is not None and f["least_margin"][2] <= 0:
        return "winding %s at %.1f C, its maximum" % f["least_margin"][:2]
    return None


def zmp_fault(summary):
    z = summary.get("zmp_inside_planned_single_support_fraction")
    if z is None or z < ZMP_INSIDE_MIN:
        return "ZMP inside %s of the planned single support (< %g)" % (z, ZMP_INSIDE_MIN)
    return None


def judge_walk(summary, log, planned_m):
    """(ok, info) of one walk: info has the reason, the cruise speed and the
    cost of transport over the cruise"""
    info = {"reason": common_faults(summary), "cruise_mps": None, "cot": None}
    if info["reason"] is None and (summary.get("distance_forward_m") or 0) < DISTANCE_MIN_SHARE * planned_m:
        info["reason"] = "walked %.3f m of %.3f m" % (summary.get("distance_forward_m") or 0, planned_m)
    if info["reason"] is None:
        info["reason"] = zmp_fault(summary)
    c = cruise(log) if log is not None else None
    if c is not None:
        t0, t1, i0, i1 = c
        info["cruise_mps"] = (log["qpos_0"][i1] - log["qpos_0"][i0]) / (t1 - t0)
        powers = [v for k, v in log.items() if k.endswith("_power")]
        dx = log["qpos_0"][i1] - log["qpos_0"][i0]
        if powers and dx > 0:
            dt = log["time"][1] - log["time"][0]
            e = sum(max(p[i], 0.0) for p in powers for i in range(i0, i1)) * dt
            info["cot"] = e / (total_mass(summary) * GRAVITY * dx)
    elif info["reason"] is None:
        info["reason"] = "no cruise (fewer than %d lift-offs)" % (CRUISE_SKIP_START + CRUISE_SKIP_END + 2)
    return info["reason"] is None, info


# ---------------------------------------------------------------- sweeps
def base_tree(name):
    path = name if os.path.isfile(name) else os.path.join(SOURCE, "scenarios", name + ".yaml")
    with open(path) as f:
        return path, yaml.safe_load(f)


def planned_base(path, tree, drive_plan, out):
    """the base as run: with `--drive-plan off` (the default) a copy in OUT
    with the walk's drive plan off (controller.params.drive_plan.enabled),
    so the search's own timing is what the robot walks; `on` keeps the
    base, whose walk stretches any timing its drives cannot follow"""
    ctl = tree.get("controller") or {}
    if drive_plan == "on" or ctl.get("name") != "walk":
        return path
    params = ctl.setdefault("params", {})
    params.setdefault("drive_plan", {})["enabled"] = False
    os.makedirs(out, exist_ok=True)
    copy = os.path.join(os.path.abspath(out), "base_" + os.path.basename(path))
    with open(copy + ".partial", "w") as f:
        f.write("# written by scripts/capability.py: %s with the walk's drive plan off\n" % path)
        yaml.safe_dump(tree, f, sort_keys=False)
    os.replace(copy + ".partial", copy)
    return copy


def get(tree, dotted):
    for k in dotted.split("."):
        tree = tree[k]
    return tree


def yaml_value(v):
    return yaml.safe_dump(v, default_flow_style=True).strip().removesuffix("...").strip()


def write_sweep(path, base, sets, points):
    """points: [{path: value}], every point the same paths (zip mode)"""
    with open(path, "w") as f:
        f.write("# written by scripts/capability.py\n")
        f.write("name: %s\nbase: %s\nmode: zip\n" % (os.path.splitext(os.path.basename(path))[0], base))
        if sets:
            f.write("set:\n")
            for k, v in sets:
                f.write("  %s: %s\n" % (k, v))
        f.write("axes:\n")
        for p in points[0]:
            f.write("  - path: %s\n    values: [%s]\n" % (p, ", ".join(yaml_value(pt[p]) for pt in points)))


def run_sweep(a, name, points):
    """one `kubir sweep` of the points; their summaries (and folders)"""
    write_sweep(name + ".yaml", a.base_path, a.sets, points)
    cmd = ["nice", a.kubir, "sweep", name + ".yaml", "--out", name, "--jobs", str(a.jobs)] + a.sweep_args
    r = subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL)
    if r.returncode not in (0, 1):
        sys.exit("capability.py: %s failed (exit %d); see %s" % (" ".join(cmd), r.returncode, name))
    out = []
    for i in range(len(points)):
        folder = os.path.join(name, "runs", "%04d" % i)
        try:
            with open(os.path.join(folder, "summary.json")) as f:
                out.append((json.load(f), folder))
        except OSError:
            out.append(({"status": "failed", "error": "no summary.json (see %s/run.log)" % folder}, folder))
    return out


def parse_common(a):
    a.sets = []
    if a.drives:
        a.sets.append(("drives", a.drives))
    for s in a.drive:
        k, sep, v = s.partition("=")
        if not sep or k.count(".") not in (1, 2):
            sys.exit("capability.py: --drive '%s': expected GROUP.KEY=VALUE" % s)
        a.sets.append(("drive_overrides." + k, v))
    for s in a.set:
        k, sep, v = s.partition("=")
        if not sep:
            sys.exit("capability.py: --set '%s': expected PATH=VALUE" % s)
        a.sets.append((k, v))
    a.designs = None
    if getattr(a, "design", None):
        base, sets, a.designs = read_designs(a.design)
        a.base = a.base or base
        a.sets = [(k, v) for k, v in sets if k != "drives" or not a.drives] + a.sets
    a.base = a.base or "walk_forward_ideal"
    a.base_path, a.tree = base_tree(a.base)
    os.makedirs(a.out, exist_ok=True)
    a.base_path = planned_base(a.base_path, a.tree, a.drive_plan, a.out)


def scale_range(text):
    lo, sep, hi = text.partition(":")
    if not sep or float(lo) <= 0 or float(hi) <= float(lo):
        sys.exit("capability.py: --scales '%s': expected LOW:HIGH, 0 < LOW < HIGH" % text)
    return float(lo), float(hi)


def timing(a, scale):
    """the gait's times at `scale` and the run's duration for `steps`"""
    g = a.tree["controller"]["params"]["gait"]
    ss, ds = g["single_support_time"] * scale, g["double_support_time"] * scale
    return ss, ds


def walk_duration(a, period, steps):
    g = a.tree["controller"]["params"]["gait"]
    return round(g.get("start_time", 1.0) + g.get("start_hold", 0.3) + (steps + 1) * period
                 + g.get("stop_time", 0.8) + SETTLE_TIME, 3)


def fmt(v, spec="%.3f"):
    return "" if v is None else spec % v


# ----------------------------------------------------------------- walk
WALK_HEAD = ["step_length_m", "time_scale", "single_support_s", "double_support_s",
             "planned_speed_mps", "sustained", "reason", "cruise_speed_mps", "cost_of_transport",
             "zmp_inside", "most_at_voltage", "voltage_share", "most_at_current", "current_share",
             "hottest_winding", "hottest_c", "folder"]


def walk_row(length, scale, ss, ds, ok, info, summary, folder):
    f = drive_figures(summary) or {}
    v, c, h = f.get("voltage", ("", None)), f.get("current", ("", None)), f.get("hottest", ("", None))
    return [length, scale, round(ss, 6), round(ds, 6), fmt(length / (ss + ds), "%.4f"),
            "yes" if ok else "no", info["reason"] or "", fmt(info["cruise_mps"], "%.4f"),
            fmt(info["cot"]), fmt(summary.get("zmp_inside_planned_single_support_fraction")),
            v[0], fmt(v[1]), c[0], fmt(c[1]), h[0], fmt(h[1], "%.1f"), folder]


def read_catalogue():
    """model/motors.csv: name -> its row (text by column name)"""
    with open(os.path.join(SOURCE, "model", "motors.csv"), encoding="utf-8") as f:
        rows = [line for line in f.read().splitlines() if line and not line.startswith("#")]
    head = rows[0].split(",")
    out = {}
    for line in rows[1:]:
        r = dict(zip(head, line.split(",", len(head) - 1)))
        out[r["name"]] = r
    return out


def read_motor_masses():
    """name -> mass [kg] from model/motors.csv's `mass` column [g]"""
    return {n: float(r["mass"]) * 1e-3 for n, r in read_catalogue().items()}


def added_mass(design):
    """the motors' added mass [kg] of a design: every `drive_overrides.G.motor`
    of a leg-pitch group, both sides, against the model's motor"""
    masses = read_motor_masses()
    total = 0.0
    for path, value in design:
        parts = path.split(".")
        if len(parts) == 3 and parts[0] == "drive_overrides" and parts[2] == "motor":
            for kind in GROUP_KINDS.get(parts[1], ()):
                total += 2 * (masses[str(value)] - masses[MODEL_MOTOR[kind]])
    return total


def read_designs(path):
    """a sweep file's points as designs: [[(path, value)]], and its base and
    set (the walk search's base and sets)"""
    with open(path) as f:
        doc = yaml.safe_load(f)
    axes = doc.get("axes") or []
    for ax in axes:
        if "values" not in ax:
            sys.exit("capability.py: --design %s: axis %s: only `values` axes" % (path, ax.get("path")))
    if doc.get("mode", "grid") == "zip":
        n = len(axes[0]["values"])
        designs = [[(ax["path"], ax["values"][i]) for ax in axes] for i in range(n)]
    else:
        designs = [[]]
        for ax in axes:
            designs = [d + [(ax["path"], v)] for d in designs for v in ax["values"]]
    # the search owns the gait's steps, length and times and the duration
    sets = [(k, v) for k, v in (doc.get("set") or {}).items()
            if k != "duration" and not k.startswith(GAIT)]
    return doc.get("base"), sets, designs


def cmd_walk(a):
    lo, hi = scale_range(a.scales)
    lengths = [float(x) for x in a.lengths.split(",")]
    designs = a.designs or [[]]
    cells = [Cell((k, L), easy=hi, hard=lo, tol=a.tol, log=True)
             for k in range(len(designs)) for L in lengths]
    rows = []
    design_head = [p for p, _ in designs[0]]

    def run_round(r, todo):
        points = []
        for c, s in todo:
            ss, ds = timing(a, s)
            pt = {p: v for p, v in designs[c.key[0]]}
            pt.update({GAIT + "steps": a.steps, GAIT + "step_length": c.key[1],
                       GAIT + "single_support_time": round(ss, 6),
                       GAIT + "double_support_time": round(ds, 6),
                       "duration": walk_duration(a, ss + ds, a.steps)})
            points.append(pt)
        results = []
        for (c, s), pt, (summary, folder) in zip(todo, points, run_sweep(a, os.path.join(a.out, "round_%02d" % r), points)):
            log_path = os.path.join(folder, "log.csv")
            log = read_log(log_path, ("_power",)) if os.path.exists(log_path) else None
            ok, info = judge_walk(summary, log, a.steps * c.key[1])
            info["summary"] = summary
            info["folder"] = folder
            rows.append([v for _, v in designs[c.key[0]]] +
                        walk_row(c.key[1], s, pt[GAIT + "single_support_time"],
                                 pt[GAIT + "double_support_time"], ok, info, summary, folder))
            results.append((ok, info))
        write_csv(os.path.join(a.out, "walk.csv"), design_head + WALK_HEAD, rows)
        return results

    search(cells, run_round, a.rounds)
    limits = []
    for c in cells:
        good = c.results[c.good][1] if c.good is not None else None
        bad = c.results[c.bad][1] if c.bad is not None else None
        gf = drive_figures(good["summary"]) if good else None
        heat = cruise_heat(good["folder"], a.horizon) if good else ["", ""]
        limits.append([v for _, v in designs[c.key[0]]] + [
            "%.2f" % added_mass(designs[c.key[0]]), c.key[1], fmt(c.good, "%.7g"),
            fmt(good["cruise_mps"], "%.4f") if good else "", fmt(good["cot"]) if good else "",
            ("%s %.3f" % gf["voltage"]) if gf else "",
            ("%s %.1f" % (gf["least_margin"][0], gf["least_margin"][2])) if gf else "",
            fmt(c.bad, "%.7g"), bad["reason"] if bad else "", c.verdict()] + heat)
    write_csv(os.path.join(a.out, "walk_limits.csv"),
              design_head + ["added_motor_mass_kg", "step_length_m", "sustained_scale",
                             "cruise_speed_mps", "cost_of_transport", "most_at_voltage_share",
                             "least_winding_margin_c", "next_faster_scale", "next_faster_reason",
                             "verdict"] + HEAT_HEAD, limits)
    with open(os.path.join(a.out, "walk_limits.csv")) as f:
        sys.stdout.write(f.read())
    n = len(design_head)
    for k in range(len(designs)):
        mine = [lim for lim in limits[k * len(lengths):(k + 1) * len(lengths)] if lim[n + 3]]
        best = max(mine, key=lambda lim: float(lim[n + 3]), default=None)
        label = ", ".join("%s=%s" % pv for pv in designs[k]) or "the base (--drives, --drive)"
        if best:
            print("%s: fastest sustained walk %s m/s cruise (step %s m, time scale %s); heat at "
                  "that pace: hottest steady state [C] %s, first winding at its maximum [min] %s" %
                  (label, best[n + 3], best[n + 1], best[n + 2], best[-2], best[-1]))
        else:
            print("%s: no sustained walk in the range" % label)


def write_csv(path, head, rows):
    with open(path + ".partial", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(head)
        w.writerows(rows)
    os.replace(path + ".partial", path)


# --------------------------------------------------------------- thermal
def read_motor_thermal():
    """name -> {Rth1, Rth2 [K/W], tau_w, tau_m [s], T_max [C]} from model/motors.csv"""
    return {n: {k: float(r[k]) for k in ("Rth1", "Rth2", "tau_w", "tau_m", "T_max")}
            for n, r in read_catalogue().items()}


def steady_winding(i2, r25, rth, ambient=AMBIENT):
    """the winding's steady state [C] at a mean I^2 [A^2]: T = Ta + Rth
    R25 (1 + a (T - 25)) I^2 (MOTORS.md §6), or inf past thermal runaway"""
    k = rth * r25 * i2
    den = 1 - k * COPPER_ALPHA
    return math.inf if den <= 0 else (ambient + k * (1 - 25 * COPPER_ALPHA)) / den


class Thermal:
    """the drive model's two-node winding / housing network (src/analytic/
    drive.cc, MOTORS.md §6): P = R25 (1 + a (Tw - 25)) I^2 into the winding,
    Rth1 to the housing, Rth2 to the ambient, explicit Euler"""

    def __init__(self, motor, r25, ambient=AMBIENT):
        self.m, self.r25, self.ambient = motor, r25, ambient
        self.tw = self.th = ambient
        # the drive model's own step bound: 1e-3 of the fastest time constant
        self.h = 1e-3 * min(motor["tau_w"], motor["tau_m"])

    def advance(self, i2, dt):
        """dt [s] at a mean I^2 [A^2], in steps of at most h"""
        n = max(1, math.ceil(dt / self.h))
        m, h = self.m, dt / n
        cw, ch = m["tau_w"] / m["Rth1"], m["tau_m"] / m["Rth2"]
        for _ in range(n):
            p = self.r25 * (1 + COPPER_ALPHA * (self.tw - 25)) * i2
            q_wh = (self.tw - self.th) / m["Rth1"]
            q_ha = (self.th - self.ambient) / m["Rth2"]
            self.tw += h * (p - q_wh) / cw
            self.th += h * (q_wh - q_ha) / ch


def minutes_to_max(motor, r25, times, currents, i2_after, t_from, horizon_min):
    """the network run over the log's currents up to time t_from, then at a
    constant I^2 (the walk's last minute) on: (minutes from the start when
    the winding reaches T_max, or None within horizon_min; the winding at
    t_from by this replay, to set against the log's own)"""
    th = Thermal(motor, r25)
    at = None
    for k in range(1, len(times)):
        if times[k] > t_from:
            break
        th.advance(currents[k] ** 2, times[k] - times[k - 1])
        if at is None and th.tw >= motor["T_max"]:
            at = times[k] / 60
    replayed = th.tw
    t, step = t_from, 10.0  # [s] the extrapolation's reporting step
    while at is None and t < horizon_min * 60:
        th.advance(i2_after, step)
        t += step
        if th.tw >= motor["T_max"]:
            at = t / 60
    return at, replayed


def thermal_steps(a, period):
    """the regular walk's steps for a walk of a.minutes at `period` per step:
    the walk from the first lift-off to the last touchdown ((steps + 1)
    periods, the closing step included) at least a.minutes long"""
    steps = max(1, math.ceil(a.minutes * 60 / period) - 1)
    if steps > MAX_WALK_STEPS:
        sys.exit("capability.py: thermal: %g min at %.3f s a step needs %d steps, more than the "
                 "walk controller's %d" % (a.minutes, period, steps, MAX_WALK_STEPS))
    return steps


def winding_heat(log, joints, w0, w1, horizon):
    """per joint with a drive model (hottest steady state first) the heat of
    the walk in rows w0 .. w1 of the log: the winding's course in the log,
    the steady state at the window's mean I^2, and the minutes from the start
    until the winding reaches its maximum: in the log, else (when the steady
    state lies above it) the drive's network replayed over the log's currents
    up to row w1 and run on at the window's I^2 (minutes_to_max, up to
    `horizon` minutes)"""
    thermal = read_motor_thermal()
    t = log["time"]
    out = []
    for j, d in sorted(joints.items()):
        col, cur = log.get(j + "_winding_temp"), log.get(j + "_current")
        if not col or d.get("winding_temp_margin_c") is None or d.get("motor") not in thermal:
            continue
        motor = thermal[d["motor"]]
        t_max = d["peak_winding_temp_c"] + d["winding_temp_margin_c"]
        over = next((t[i] for i in range(len(col)) if col[i] >= t_max), None)
        i2 = sum(c * c for c in cur[w0:w1]) / max(1, w1 - w0)
        steady = steady_winding(i2, d["resistance_ohm"], motor["Rth1"] + motor["Rth2"])
        extrapolated, replayed = None, None
        if over is None and steady > t_max:
            extrapolated, replayed = minutes_to_max(motor, d["resistance_ohm"], t, cur, i2, t[w1],
                                                    horizon)
        out.append({"joint": j, "motor": d["motor"], "end_c": col[-1], "peak_c": max(col),
                    "max_c": t_max, "rise_k": col[w1] - col[w0], "steady_c": steady,
                    "in_log_min": over / 60 if over is not None else None,
                    "extrapolated_min": extrapolated,
                    "replay_error_k": replayed - col[w1] if replayed is not None else None})
    out.sort(key=lambda h: -float("%.1f" % h["steady_c"]))
    return out


def first_at_max(heat):
    """(minutes, joint, how) of the first winding at its maximum, or None"""
    first = [(h["in_log_min"], h["joint"], "in the walk") for h in heat if h["in_log_min"] is not None]
    first += [(h["extrapolated_min"], h["joint"], "extrapolated") for h in heat
              if h["extrapolated_min"] is not None]
    return min(first) if first else None


# the design tables' heat columns (walk_limits.csv, the design page)
HEAT_HEAD = ["cruise_hottest_steady_c", "cruise_first_at_max_min"]


def run_heat(folder, horizon):
    """a walk run's winding_heat over its cruise's rows (the log's currents,
    then the cruise's mean I^2 on), or why not (a text)"""
    log_path, summary_path = os.path.join(folder, "log.csv"), os.path.join(folder, "summary.json")
    if not (os.path.exists(log_path) and os.path.exists(summary_path)):
        return "no log (%s)" % folder
    with open(summary_path) as f:
        joints = json.load(f).get("drives", {}).get("joints") or {}
    log = read_log(log_path, ("_winding_temp", "_current"))
    c = cruise(log)
    if c is None:
        return "no cruise"
    return winding_heat(log, joints, c[2], c[3], horizon) or "no drive model"


def heat_texts(heat, horizon):
    """HEAT_HEAD's two texts of a run_heat: the hottest steady state
    "JOINT C", and the first winding at its maximum "JOINT MINUTES" (from
    the start), "holds" (every steady state below its maximum) or "JOINT >
    HORIZON" (above it, not reached within the horizon); or why not, twice"""
    if isinstance(heat, str):
        return [heat, heat]
    hottest = "%s %.1f" % (heat[0]["joint"], heat[0]["steady_c"])
    first = first_at_max(heat)
    if first:
        return [hottest, "%s %.2f" % (first[1], first[0])]
    above = [h for h in heat if h["steady_c"] > h["max_c"]]
    if above:
        return [hottest, "%s > %g" % (above[0]["joint"], horizon)]
    return [hottest, "holds"]


def cruise_heat(folder, horizon):
    return heat_texts(run_heat(folder, horizon), horizon)


THERMAL_HEAD = ["joint", "end_c", "peak_c", "max_c", "rise_last_minute_k", "steady_state_c",
                "minutes_to_max", "minutes_to_max_extrapolated", "replay_error_k"]


def thermal_table(summary, log, horizon):
    """a long walk's winding_heat at its last minute of walking (before the
    closing step, or before the fall's last FALL_MARGIN), thermal.csv's rows
    and the minutes walked"""
    joints = summary.get("drives", {}).get("joints") or {}
    t = log["time"]
    end_t = t[-1] - (FALL_MARGIN if summary.get("fell") else SETTLE_TIME)
    walk_end = max(1, next((i for i in range(len(t)) if t[i] >= end_t), len(t) - 1))
    walk_min = next(i for i in range(len(t)) if t[i] >= t[walk_end] - 60)
    heat = winding_heat(log, joints, walk_min, walk_end, horizon)
    rows = [[h["joint"], "%.1f" % h["end_c"], "%.1f" % h["peak_c"], "%.1f" % h["max_c"],
             "%.2f" % h["rise_k"], "%.1f" % h["steady_c"], fmt(h["in_log_min"], "%.2f"),
             fmt(h["extrapolated_min"], "%.1f"), fmt(h["replay_error_k"], "%.2f")] for h in heat]
    return heat, rows, t[walk_end] / 60


def cmd_thermal(a):
    ss, ds = timing(a, a.scale)
    period = ss + ds
    steps = thermal_steps(a, period)
    duration = walk_duration(a, period, steps)
    point = {GAIT + "steps": steps, GAIT + "step_length": a.length,
             GAIT + "single_support_time": round(ss, 6), GAIT + "double_support_time": round(ds, 6),
             "duration": round(duration, 3)}
    (summary, folder), = run_sweep(a, os.path.join(a.out, "thermal"), [point])
    reason = common_faults(summary)
    if not os.path.exists(os.path.join(folder, "log.csv")):
        sys.exit("capability.py: thermal: %s" % reason)
    log = read_log(os.path.join(folder, "log.csv"), ("_winding_temp", "_current"))
    heat, rows, walked = thermal_table(summary, log, a.horizon)
    write_csv(os.path.join(a.out, "thermal.csv"), THERMAL_HEAD, rows)
    print("thermal: %d steps of %g m at %.3f s per step, %.2f min simulated (%.2f walking): %s" %
          (steps, a.length, period, duration / 60, walked, reason or "completed, no fall"))
    print("joint, end C, peak C, max C, rise over the walk's last minute K, steady state C,"
          " minutes to max"
          " (in the walk), minutes to max (extrapolated at the last minute's I^2, up to %g),"
          " replay error K" % a.horizon)
    for r in rows[:8]:
        print("  " + ", ".join(r))
    first = first_at_max(heat)
    if first:
        m, j, how = first
        print("first winding at its maximum: %s after %.2f min (%s)" % (j, m, how))
    else:
        print("no winding reaches its maximum (in the walk, or within %g min at its last minute's "
              "current)" % a.horizon)


# ------------------------------------------------------- stairs and slope
def judge_terrain(summary, planned_rise):
    reason = common_faults(summary)
    if reason is None:
        climbed = (summary.get("terrain") or {}).get("height_climbed_m") or 0.0
        if abs(climbed - planned_rise) > HEIGHT_TOLERANCE:
            reason = "height changed %.3f m of %.3f m" % (climbed, planned_rise)
    return reason is None, {"reason": reason}


def cmd_terrain(a, kind):
    part = a.tree["terrain"][0]
    if part.get("type") != kind:
        sys.exit("capability.py: %s's terrain[0] is no %s" % (a.base, kind))
    key = "rise" if kind == "stairs" else "angle_deg"
    # stairs: a positive rise, down when `up: false`; a slope down: a
    # negative angle
    down = part.get("up", True) is False if kind == "stairs" else part[key] < 0
    if down != (a.way == "down"):
        sys.exit("capability.py: %s goes %s, not %s" % (a.base, "down" if down else "up", a.way))
    sign = -1 if down else 1
    easy = 0.02 if kind == "stairs" else 2.0 * sign
    hard = a.max if kind == "stairs" else a.max * sign
    cells = [Cell(a.way, easy=easy, hard=hard, tol=a.tol)]
    rows = []
    ss, ds = timing(a, a.scale)

    def run_round(r, todo):
        points = []
        for _, v in todo:
            pt = {"terrain[0].%s" % key: v, "duration": round(a.tree["duration"] * a.scale, 3)}
            if a.scale != 1:
                pt[GAIT + "single_support_time"] = round(ss, 6)
                pt[GAIT + "double_support_time"] = round(ds, 6)
            points.append(pt)
        results = []
        for (c, v), (summary, folder) in zip(todo, run_sweep(a, os.path.join(a.out, "round_%02d" % r), points)):
            if kind == "stairs":
                rise = sign * part["count"] * v
            else:
                rise = part["length"] * math.sin(math.radians(v))
            ok, info = judge_terrain(summary, rise)
            rows.append([v, "yes" if ok else "no", info["reason"] or "", folder])
            results.append((ok, info))
        write_csv(os.path.join(a.out, kind + ".csv"), [key, "ok", "reason", "folder"], rows)
        return results

    search(cells, run_round, a.rounds)
    print("%s %s: %s" % (kind, a.way, cells[0].verdict()))


# ------------------------------------------------------------------ turn
def planned_turn(steps, turn):
    """the soles' mean heading after a walk of `steps` turning `turn` each
    and its closing step: each step lands at the pelvis heading (midway
    between the feet) + turn, the closing one at the pelvis heading (the
    footstep plan of controllers/walk/footstep_plan.cc, FromParams)"""
    feet = [0.0, 0.0]
    heading = 0.0
    for i in range(1, steps + 2):
        swing = i % 2
        landed = heading if i == steps + 1 else heading + turn
        heading = 0.5 * (feet[1 - swing] + landed)
        feet[swing] = landed
    return 0.5 * (feet[0] + feet[1])


def cmd_turn(a):
    lo, hi = scale_range(a.scales)
    cells = [Cell(a.turn_deg, easy=hi, hard=lo, tol=a.tol, log=True)]
    g = a.tree["controller"]["params"]["gait"]
    steps = g["steps"]
    rows = []

    def run_round(r, todo):
        points = []
        for c, s in todo:
            ss, ds = timing(a, s)
            points.append({GAIT + "turn_deg": c.key, GAIT + "single_support_time": round(ss, 6),
                           GAIT + "double_support_time": round(ds, 6),
                           "duration": walk_duration(a, ss + ds, steps)})
        results = []
        for (c, s), (summary, folder) in zip(todo, run_sweep(a, os.path.join(a.out, "round_%02d" % r), points)):
            reason = common_faults(summary) or zmp_fault(summary)
            turned = (summary.get("walk_end") or {}).get("feet_turned_deg") or 0.0
            planned = planned_turn(steps, c.key)
            if reason is None and abs(turned) < TURN_MIN_SHARE * abs(planned):
                reason = "turned %.1f deg of %.1f" % (turned, planned)
            rate = None
            log_path = os.path.join(folder, "log.csv")
            if os.path.exists(log_path):
                log = read_log(log_path)
                cr = cruise(log)
                if cr:
                    t0, t1, i0, i1 = cr
                    turn = math.degrees(yaw(log, i1) - yaw(log, i0))
                    turn = (turn + 180) % 360 - 180
                    rate = turn / (t1 - t0)
            ok = reason is None
            rows.append([c.key, s, "yes" if ok else "no", reason or "", fmt(rate, "%.2f"), folder])
            results.append((ok, {"reason": reason, "rate": rate}))
        write_csv(os.path.join(a.out, "turn.csv"),
                  ["turn_deg", "time_scale", "ok", "reason", "cruise_turn_rate_deg_s", "folder"], rows)
        return results

    search(cells, run_round, a.rounds)
    c = cells[0]
    best = c.results[c.good][1]["rate"] if c.good is not None else None
    print("turn in place, %g deg per step: %s; cruise turn rate %s deg/s" % (a.turn_deg, c.verdict(), fmt(best, "%.2f")))


# ------------------------------------------------------------------- cot
def cmd_cot(a):
    with open(os.path.join(a.folder, "walk.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["sustained"] == "yes" and r["cost_of_transport"]]
    rows.sort(key=lambda r: float(r["cruise_speed_mps"]))
    print("cruise_speed_mps,cost_of_transport,step_length_m,time_scale")
    for r in rows:
        print("%s,%s,%s,%s" % (r["cruise_speed_mps"], r["cost_of_transport"], r["step_length_m"], r["time_scale"]))


# -------------------------------------------------- the table's rows' checks
ROW_KINDS = {
    # kind: (the figure's keys, the keys `short` may replace)
    "walk": (("step_length", "time_scale", "steps"), ("steps",)),
    "thermal": (("step_length", "time_scale", "minutes"), ("minutes",)),
    "push": (("impulse",), ("impulse",)),
    "stairs": (("rise", "time_scale"), ()),
    "slope": (("angle_deg", "time_scale"), ()),
    "turn": (("turn_deg", "time_scale"), ()),
}
# a figure's optional keys: push: start, the push's start [s] (absent: the
# base's disturbances[0].start), e.g. a phase of a walk: one for every
# direction, or a mapping of the impulse's directions to theirs
ROW_OPTIONAL = {"push": ("start",)}
ROW_KEYS = ("name", "row", "kind", "base", "set", "figure", "expect", "short", "measured",
            "measure")
PUSH_DIRECTIONS = {"+x": (1, 0), "-x": (-1, 0), "+y": (0, 1), "-y": (0, -1)}


class LineLoader(yaml.SafeLoader):
    """a YAML loader that keeps each mapping's line (as `__line__`, 1-based)"""


def _mapping_with_line(loader, node):
    m = loader.construct_mapping(node, deep=True)
    m["__line__"] = node.start_mark.line + 1
    return m


LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping_with_line)


def _plain(v):
    """a loaded value without the loader's `__line__` keys"""
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items() if k != "__line__"}
    if isinstance(v, list):
        return [_plain(x) for x in v]
    return v


def read_rows(path):
    """the rows file: [row dict] (every key checked); one message naming
    file:line, the key and the value, and exit 2, on the first fault"""
    try:
        with open(path) as f:
            doc = yaml.load(f, Loader=LineLoader)
    except (OSError, yaml.YAMLError) as e:
        sys.exit("capability.py: %s: %s" % (path, e))

    def fail(line, key, value, why):
        print("capability.py: %s:%d: %s: %r: %s" % (path, line, key, value, why), file=sys.stderr)
        sys.exit(2)

    if not isinstance(doc, dict) or not isinstance(doc.get("rows"), list) or not doc["rows"]:
        fail(1, "rows", None, "expected a list of rows")
    rows, names = [], set()
    for r in doc["rows"]:
        if not isinstance(r, dict):
            fail(1, "rows", r, "a row is a mapping")
        line = r["__line__"]
        for k in r:
            if k != "__line__" and k not in ROW_KEYS:
                fail(line, k, r[k], "unknown key (expected one of %s)" % ", ".join(ROW_KEYS))
        for k in ("name", "kind", "base", "figure"):
            if k not in r:
                fail(line, k, None, "missing")
        if not isinstance(r["name"], str) or not r["name"].replace("_", "").isalnum():
            fail(line, "name", r["name"], "letters, digits and _ only")
        if r["name"] in names:
            fail(line, "name", r["name"], "a second row of that name")
        names.add(r["name"])
        if r["kind"] not in ROW_KINDS:
            fail(line, "kind", r["kind"], "expected one of %s" % ", ".join(ROW_KINDS))
        keys, short_keys = ROW_KINDS[r["kind"]]
        fig = r["figure"]
        if not isinstance(fig, dict):
            fail(line, "figure", fig, "a mapping")
        for k in keys:
            if k not in fig:
                fail(fig["__line__"], "figure." + k, None, "missing (a %s row needs %s)" %
                     (r["kind"], ", ".join(keys)))
        for k in fig:
            if k != "__line__" and k not in keys + ROW_OPTIONAL.get(r["kind"], ()):
                fail(fig["__line__"], "figure." + k, fig[k], "not a key of a %s row" % r["kind"])
            elif k in ("step_length", "time_scale", "minutes", "rise") and (
                    not isinstance(fig[k], (int, float)) or isinstance(fig[k], bool) or fig[k] <= 0):
                fail(fig["__line__"], "figure." + k, fig[k], "a number > 0")
            elif k in ("steps",) and (not isinstance(fig[k], int) or not 1 <= fig[k] <= MAX_WALK_STEPS):
                fail(fig["__line__"], "figure." + k, fig[k], "a whole number 1..%d" % MAX_WALK_STEPS)
            elif k in ("angle_deg", "turn_deg") and (
                    not isinstance(fig[k], (int, float)) or isinstance(fig[k], bool)):
                fail(fig["__line__"], "figure." + k, fig[k], "a number")
        if r["kind"] == "push":
            imp = fig["impulse"]
            if not isinstance(imp, dict) or not [k for k in imp if k != "__line__"]:
                fail(fig["__line__"], "figure.impulse", imp, "a mapping of directions (+x, -x, +y, -y) to N s")
            for d, j in imp.items():
                if d == "__line__":
                    continue
                if d not in PUSH_DIRECTIONS:
                    fail(imp["__line__"], "figure.impulse." + str(d), j, "expected +x, -x, +y or -y")
                if not isinstance(j, (int, float)) or isinstance(j, bool) or j < 0:
                    fail(imp["__line__"], "figure.impulse." + d, j, "a number >= 0 [N s]")
            start = fig.get("start")
            if isinstance(start, dict):
                dirs = sorted(k for k in imp if k != "__line__")
                if sorted(k for k in start if k != "__line__") != dirs:
                    fail(start["__line__"], "figure.start", _plain(start), "a start [s] for each "
                         "of the impulse's directions (%s)" % ", ".join(dirs))
                starts = [("figure.start." + d, start[d]) for d in dirs]
            else:
                starts = [] if start is None else [("figure.start", start)]
            for k, v in starts:
                if not isinstance(v, (int, float)) or isinstance(v, bool) or v <= 0:
                    fail(fig["__line__"] if k == "figure.start" else start["__line__"], k, v,
                         "a number > 0 [s]")
        short = r.get("short")
        if short is not None:
            if not isinstance(short, dict):
                fail(line, "short", short, "a mapping (of %s)" % (", ".join(short_keys) or "nothing"))
            for k in short:
                if k != "__line__" and k not in short_keys:
                    fail(short["__line__"], "short." + k, short[k], "a %s row's short check may set "
                         "only %s" % (r["kind"], ", ".join(short_keys) or "nothing"))
            # a push row's short check: some of the figure's directions, at the figure's impulse
            imp = short.get("impulse")
            if imp is not None:
                if not isinstance(imp, dict) or not [k for k in imp if k != "__line__"]:
                    fail(short["__line__"], "short.impulse", imp, "a mapping of some of the "
                         "figure's directions to their impulse")
                for d, j in imp.items():
                    if d != "__line__" and fig["impulse"].get(d) != j:
                        fail(imp["__line__"], "short.impulse." + str(d), j, "not the figure's "
                             "(figure.impulse.%s: %s)" % (d, fig["impulse"].get(d, "absent")))
        if r.get("expect", "ok") not in ("ok", "fails"):
            fail(line, "expect", r["expect"], "expected ok or fails")
        if not isinstance(r.get("set", {}), dict):
            fail(line, "set", r["set"], "a mapping of dotted paths to values")
        rows.append(_plain(r))
    return rows


def row_checks(row, long):
    """a row's runs: [(label, point, judge)], judge(summary, folder) -> reason
    or None (ok); the figure, with `short`'s keys unless `long`"""
    fig = dict(row["figure"])
    if not long:
        fig.update(row.get("short") or {})
    _, tree = base_tree(os.path.join(SOURCE, row["base"]) if os.sep in row["base"] else row["base"])

    class A:  # the base, as the measurement's commands see it
        pass
    a = A()
    a.tree = tree
    kind = row["kind"]
    if kind in ("walk", "thermal"):
        ss, ds = timing(a, fig["time_scale"])
        if kind == "walk":
            steps = fig["steps"]
        else:
            a.minutes = fig["minutes"]
            steps = thermal_steps(a, ss + ds)
        point = {GAIT + "steps": steps, GAIT + "step_length": fig["step_length"],
                 GAIT + "single_support_time": round(ss, 6),
                 GAIT + "double_support_time": round(ds, 6),
                 "duration": walk_duration(a, ss + ds, steps)}
        planned = steps * fig["step_length"]

        def judge(summary, folder):
            if kind == "thermal":
                reason = common_faults(summary)
                walked = summary.get("distance_forward_m") or 0
                if reason is None and walked < DISTANCE_MIN_SHARE * planned:
                    reason = "walked %.3f m of %.3f m" % (walked, planned)
                return reason
            log_path = os.path.join(folder, "log.csv")
            log = read_log(log_path, ("_power",)) if os.path.exists(log_path) else None
            return judge_walk(summary, log, planned)[1]["reason"]
        label = "%d steps of %g m at %g x" % (steps, fig["step_length"], fig["time_scale"])
        if kind == "thermal":
            label += " (%g min)" % fig["minutes"]
        return [(label, point, judge)]
    if kind == "push":
        out = []
        for d, j in fig["impulse"].items():
            ux, uy = PUSH_DIRECTIONS[d]
            point = {"disturbances[0].impulse": [ux * j, uy * j, 0]}
            at = ""
            if "start" in fig:
                start = fig["start"][d] if isinstance(fig["start"], dict) else fig["start"]
                point["disturbances[0].start"] = start
                at = " at %g s" % start

            def judge(summary, folder):
                if summary.get("status") != "completed":
                    return "run %s: %s" % (summary.get("status"), summary.get("error", ""))
                if summary.get("fell"):
                    return "fell %.2f s (%s)" % (summary["fall_time"], summary.get("fall_reason", ""))
                return None
            out.append(("%s %g N s%s" % (d, j, at), point, judge))
        return out
    if kind in ("stairs", "slope"):
        part = tree["terrain"][0]
        key = "rise" if kind == "stairs" else "angle_deg"
        v, scale = fig[key], fig["time_scale"]
        ss, ds = timing(a, scale)
        point = {"terrain[0].%s" % key: v, "duration": round(tree["duration"] * scale, 3)}
        if scale != 1:
            point[GAIT + "single_support_time"] = round(ss, 6)
            point[GAIT + "double_support_time"] = round(ds, 6)
        if kind == "stairs":
            rise = (-1 if part.get("up", True) is False else 1) * part["count"] * v
        else:
            rise = part["length"] * math.sin(math.radians(v))
        return [("%s %g at %g x" % (key, v, scale), point,
                 lambda summary, folder: judge_terrain(summary, rise)[1]["reason"])]
    # turn
    steps = tree["controller"]["params"]["gait"]["steps"]
    ss, ds = timing(a, fig["time_scale"])
    point = {GAIT + "turn_deg": fig["turn_deg"], GAIT + "single_support_time": round(ss, 6),
             GAIT + "double_support_time": round(ds, 6),
             "duration": walk_duration(a, ss + ds, steps)}
    planned = planned_turn(steps, fig["turn_deg"])

    def judge_turn(summary, folder):
        reason = common_faults(summary) or zmp_fault(summary)
        turned = (summary.get("walk_end") or {}).get("feet_turned_deg") or 0.0
        if reason is None and abs(turned) < TURN_MIN_SHARE * abs(planned):
            reason = "turned %.1f deg of %.1f" % (turned, planned)
        return reason
    return [("%g deg a step at %g x" % (fig["turn_deg"], fig["time_scale"]), point, judge_turn)]


def cmd_check(a):
    """every row's check at its recorded figure (the ctest's); exit 1 if one
    does not hold"""
    rows = read_rows(a.rows)
    if a.only:
        unknown = [n for n in a.only.split(",") if n not in [r["name"] for r in rows]]
        if unknown:
            sys.exit("capability.py: check: --only: no row %s in %s" % (", ".join(unknown), a.rows))
        rows = [r for r in rows if r["name"] in a.only.split(",")]
    if not a.long:
        skipped = [r["name"] for r in rows if r.get("short") is None]
        rows = [r for r in rows if r.get("short") is not None]
        if skipped:
            print("check: long only (run with --long): %s" % ", ".join(skipped))
    os.makedirs(a.out, exist_ok=True)
    # every run a one-point sweep of its own; up to --jobs at once
    work = []
    for r in rows:
        for k, (label, point, judge) in enumerate(row_checks(r, a.long)):
            work.append((r, label, point, judge, os.path.join(a.out, "%s_%d" % (r["name"], k))))

    def one(w):
        r, label, point, judge, name = w

        class S:
            pass
        s = S()
        s.kubir, s.jobs, s.sweep_args = a.kubir, 1, a.sweep_args
        path, tree = base_tree(os.path.join(SOURCE, r["base"]) if os.sep in r["base"] else r["base"])
        s.base_path = planned_base(path, tree, a.drive_plan, name + "_base")
        s.sets = [(k, yaml_value(v)) for k, v in (r.get("set") or {}).items()]
        # a fresh run: a sweep resumes what its folder holds, which would
        # judge an earlier build's run
        shutil.rmtree(name, ignore_errors=True)
        (summary, folder), = run_sweep(s, name, [point])
        return judge(summary, folder), folder

    from concurrent.futures import ThreadPoolExecutor
    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        results = list(pool.map(one, work))
    failed = 0
    for (r, label, _, _, _), (reason, folder) in zip(work, results):
        want_ok = r.get("expect", "ok") == "ok"
        holds = (reason is None) == want_ok
        failed += not holds
        print("%-4s %s: %s: %s (%s)%s" % (
            "ok" if holds else "FAIL", r["name"], label,
            reason or "holds", folder, "" if want_ok else " [expected to fail]"))
    print("check: %d of %d runs hold their row's figure" % (len(work) - failed, len(work)))
    return 1 if failed else 0


# ----------------------------------------------------------------- report
def design_label(head, values):
    """a design's short name: its values, each distinct one once (a motor or
    a lead set on several groups), a supply as "U V"; the current limit left
    out (it follows the motor: drive_motor.yaml's rule)"""
    parts = []
    for h, v in zip(head, values):
        key = h.split(".")[-1]
        if key == "current_limit":
            continue
        text = {"motor": "%s", "supply_voltage": "%s V"}.get(key, key + "=%s") % v
        if text not in parts:
            parts.append(text)
    return ", ".join(parts) or "the base"


def html_escape(text):
    return str(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def gnuplot_string(text):
    """a double-quoted gnuplot string: every character but letters, digits
    and inert marks as an octal escape (src/report/plot.cc's rule)"""
    inert = set(" ,.-_+=:/()[]%!?^*~<>|{}")
    return '"' + "".join(c if c.isalnum() and c.isascii() or c in inert else
                         "".join("\\%03o" % b for b in c.encode()) for c in text) + '"'


def run_gnuplot(script, path, log):
    with open(path, "w") as f:
        f.write(script)
    with open(path) as f, open(log, "w") as err:
        r = subprocess.run(["gnuplot"], stdin=f, stdout=subprocess.DEVNULL, stderr=err)
    if r.returncode != 0:
        sys.exit("capability.py: report: gnuplot failed on %s (its messages: %s)" % (path, log))


def best_designs(limits, head):
    """per design (its values, in first-seen order) the walk_limits row of
    its fastest sustained walk over the step lengths, or None"""
    out = {}
    for r in limits:
        key = tuple(r[h] for h in head)
        out.setdefault(key, None)
        if r["cruise_speed_mps"] and (out[key] is None or float(r["cruise_speed_mps"])
                                      > float(out[key]["cruise_speed_mps"])):
            out[key] = r
    return out


def best_run_folder(walk_rows, head, row):
    """the run folder of a walk_limits row's sustained sample"""
    for w in walk_rows:
        if (all(w[h] == row[h] for h in head) and w["sustained"] == "yes"
                and w["step_length_m"] == row["step_length_m"]
                and abs(float(w["time_scale"]) / float(row["sustained_scale"]) - 1) < 1e-6):
            return w["folder"]
    return None


def resolve_run_folder(walk_dir, folder):
    """a walk.csv folder as given (relative to where the search ran), else
    its round_NN/... tail under the walk folder (a study read elsewhere)"""
    if os.path.isdir(folder):
        return folder
    parts = folder.split(os.sep)
    for k in range(len(parts) - 1, -1, -1):
        if parts[k].startswith("round_"):
            here = os.path.join(walk_dir, *parts[k:])
            if os.path.isdir(here):
                return here
    return folder


def design_heats(walk_dir, limits, walk_rows, head, best, horizon):
    """per design (best_designs' keys) HEAT_HEAD's texts: walk_limits.csv's
    own when it has the columns, else from the fastest sustained run's log"""
    out = {}
    for key, r in best.items():
        if r is None:
            out[key] = ["", ""]
        elif all(h in r for h in HEAT_HEAD):
            out[key] = [r[h] for h in HEAT_HEAD]
        else:
            folder = best_run_folder(walk_rows, head, r)
            out[key] = (cruise_heat(resolve_run_folder(walk_dir, folder), horizon) if folder
                        else ["no sustained run in walk.csv"] * 2)
    return out


def read_walk_folder(folder, what):
    """a finished `walk` folder's walk_limits.csv and walk.csv rows, its
    design columns and the best row per design"""
    limits_path = os.path.join(folder, "walk_limits.csv")
    if not os.path.exists(limits_path):
        sys.exit("capability.py: %s: %s: no walk_limits.csv (not a finished `capability.py "
                 "walk` folder)" % (what, folder))
    with open(limits_path, newline="") as f:
        limits = list(csv.DictReader(f))
    with open(os.path.join(folder, "walk.csv"), newline="") as f:
        walk_rows = list(csv.DictReader(f))
    if not limits:
        sys.exit("capability.py: %s: %s has no rows" % (what, limits_path))
    cols = list(limits[0].keys())
    head = cols[:cols.index("added_motor_mass_kg")]
    return limits, walk_rows, head, best_designs(limits, head)


def cmd_heat(a):
    """per design of a `walk` folder the heat at its fastest sustained walk's
    cruise (read only: nothing is written into the folder)"""
    limits, walk_rows, head, best = read_walk_folder(a.folder, "heat")
    rows = []
    print("design, cruise m/s, step m, scale, hottest steady state at the cruise [C], first "
          "winding at its maximum [min from the start]")
    for key, r in best.items():
        label = design_label(head, key)
        if r is None:
            print("  %s: no sustained walk in the range" % label)
            continue
        folder = best_run_folder(walk_rows, head, r)
        heat = (run_heat(resolve_run_folder(a.folder, folder), a.horizon) if folder
                else "no sustained run in walk.csv")
        texts = heat_texts(heat, a.horizon)
        print("  %s: %s, %s, %s, %s, %s" % (label, r["cruise_speed_mps"], r["step_length_m"],
                                            r["sustained_scale"], texts[0], texts[1]))
        for h in heat if not isinstance(heat, str) else ():
            rows.append([label, r["cruise_speed_mps"], h["joint"], h["motor"], "%.1f" % h["max_c"],
                         "%.1f" % h["steady_c"], fmt(h["in_log_min"], "%.2f"),
                         fmt(h["extrapolated_min"], "%.2f")])
    if a.csv:
        write_csv(a.csv, ["design", "cruise_speed_mps", "joint", "motor", "max_c",
                          "cruise_steady_state_c", "minutes_to_max_in_walk",
                          "minutes_to_max_extrapolated"], rows)


def cmd_report(a):
    """DIR/report.html of a `walk` folder (with or without --design): the
    fastest sustained walk of each design against the screw lead, one curve
    per motor (or a bar per design without a lead axis), the table, and the
    best design's knee on its torque-speed plane (`kubir report` of that run)"""
    limits, walk_rows, head, best = read_walk_folder(a.folder, "report")
    heats = design_heats(a.folder, limits, walk_rows, head, best, a.horizon)
    img = os.path.join(a.folder, "report")
    os.makedirs(img, exist_ok=True)
    # the lead axis: the first screw_lead path (a file may set it per group)
    leads = [h for h in head if h.endswith("screw_lead")]
    lead = leads[0] if leads else None
    others = [h for h in head if h not in leads]
    gp = ["set datafile separator ','",
          "set terminal pngcairo size 1000,480 font 'sans,10' noenhanced",
          "set grid lc rgb '#dddddd'", "set key outside right top",
          "set output %s" % gnuplot_string(os.path.join(img, "fastest_walk.png")),
          "set ylabel 'fastest sustained cruise speed [m/s]'", "set yrange [0:*]"]
    if lead:
        groups = {}
        for key, r in best.items():
            g = tuple(v for h, v in zip(head, key) if h not in leads)
            groups.setdefault(g, []).append((float(key[head.index(lead)]) * 1000, r))
        plots = []
        for k, (g, pts) in enumerate(groups.items()):
            data = os.path.join(img, "fastest_walk_%d.csv" % k)
            with open(data, "w") as f:
                f.write("lead_mm,cruise_speed_mps\n")
                for mm, r in sorted(pts, key=lambda p: p[0]):
                    if r is not None:
                        f.write("%g,%s\n" % (mm, r["cruise_speed_mps"]))
            plots.append("%s using 1:2 with linespoints lw 2 pt 7 title %s" %
                         (gnuplot_string(data), gnuplot_string(design_label(others, g))))
        gp += ["set xlabel 'leg-pitch screw lead [mm]'",
               "set title 'Fastest sustained walk within the drives against the screw lead, per motor'",
               "plot " + ", ".join(plots)]
    else:
        data = os.path.join(img, "fastest_walk.csv")
        with open(data, "w") as f:
            f.write("index,cruise_speed_mps,label\n")
            for k, (key, r) in enumerate(best.items()):
                f.write("%d,%s,%s\n" % (k, r["cruise_speed_mps"] if r else 0,
                                        design_label(head, key).replace(",", ";")))
        gp += ["set xlabel 'design'", "set style fill solid 0.6", "set boxwidth 0.6",
               "set xtics rotate by -20", "set xrange [-0.6:%g]" % (len(best) - 0.4),
               "set title 'Fastest sustained walk within the drives per design (0: none)'",
               "plot %s using 1:2:xtic(3) with boxes notitle" % gnuplot_string(data)]
    run_gnuplot("\n".join(gp) + "\n", os.path.join(img, "design.gp"), os.path.join(img, "gnuplot.log"))
    # the best design's fastest run, on its torque-speed planes
    top = max((r for r in best.values() if r), key=lambda r: float(r["cruise_speed_mps"]), default=None)
    knee = None
    if top:
        folder = best_run_folder(walk_rows, head, top)
        if folder is None:
            sys.exit("capability.py: report: %s: walk.csv has no sustained run of the best design "
                     "(%s, step %s m, scale %s)" % (a.folder, design_label(head, [top[x] for x in head]),
                                                    top["step_length_m"], top["sustained_scale"]))
        folder = resolve_run_folder(a.folder, folder)
        r = subprocess.run([a.kubir, "report", folder], stdin=subprocess.DEVNULL,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        src = os.path.join(folder, "report", "drive_envelope_knee.png")
        if r.returncode != 0 or not os.path.exists(src):
            sys.exit("capability.py: report: `kubir report %s` made no knee figure: %s" %
                     (folder, r.stderr.strip()))
        knee = (folder, "best_knee_envelope.png")
        shutil.copyfile(src, os.path.join(img, knee[1]))
    # the page
    h = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>KUBIR-Sim design study</title>",
         "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}"
         "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px}"
         "td{text-align:right}</style></head><body>",
         "<h1>Design study: %s</h1>" % html_escape(os.path.abspath(a.folder)),
         "<p>Per design the fastest sustained walk within the drives (scripts/capability.py "
         "walk: the bisection of the gait's time scale per step length; sustained: no fall, "
         "&ge; %d %% of the planned distance, the model ZMP inside for &ge; %d %% of the planned "
         "single support, no winding at its maximum; the cruise speed from the log). The "
         "motors' added mass is both sides' motors of the leg-pitch groups set against the "
         "model's (model/motors.csv <code>mass</code>), reported, not put on the links. The "
         "heat at that pace: the drive's two-node network replayed over that run's currents, "
         "then run on at its cruise's mean I&sup2;: the hottest winding's steady state [&deg;C] "
         "and the minutes from the start until the first winding reaches its maximum "
         "(<i>holds</i>: every steady state below its maximum; <i>&gt; H</i>: not within H "
         "minutes).</p>"
         % (round(DISTANCE_MIN_SHARE * 100), round(ZMP_INSIDE_MIN * 100)),
         "<img src='report/fastest_walk.png'>", "<h2>The designs</h2><table><tr>"]
    shown = ["added_motor_mass_kg", "step_length_m", "sustained_scale", "cruise_speed_mps",
             "cost_of_transport", "most_at_voltage_share", "least_winding_margin_c",
             "next_faster_scale", "next_faster_reason"]
    h.append("".join("<th>%s</th>" % html_escape(c) for c in ["design"] + shown + HEAT_HEAD)
             + "</tr>")
    for key, r in best.items():
        label = design_label(head, key)
        if r is None:
            h.append("<tr><td>%s</td><td colspan='%d'>no sustained walk in the range</td></tr>"
                     % (html_escape(label), len(shown) + len(HEAT_HEAD)))
            continue
        bold = " style='font-weight:bold'" if r is top else ""
        h.append("<tr%s><td>%s</td>%s</tr>" % (bold, html_escape(label), "".join(
            "<td>%s</td>" % html_escape(x) for x in [r[c] for c in shown] + heats[key])))
    h.append("</table>")
    if knee:
        h.append("<h2>The best design's knees on their torque-speed plane</h2><p>%s: %s m/s "
                 "cruise, step %s m at %s &times; the base's step times (run %s; its whole "
                 "report: %s/report.html)</p><img src='report/%s'>" % (
                     html_escape(design_label(head, [top[x] for x in head])),
                     html_escape(top["cruise_speed_mps"]), html_escape(top["step_length_m"]),
                     html_escape(top["sustained_scale"]), html_escape(knee[0]),
                     html_escape(os.path.relpath(knee[0], a.folder)), knee[1]))
    else:
        h.append("<p>No design walked sustained: no torque-speed figure.</p>")
    h.append("<p style='color:#777'>Made by <code>scripts/capability.py report</code> from "
             "walk_limits.csv and walk.csv.</p></body></html>")
    out = os.path.join(a.folder, "report.html")
    with open(out + ".partial", "w", encoding="utf-8") as f:
        f.write("\n".join(h) + "\n")
    os.replace(out + ".partial", out)
    print("capability.py report: wrote %s (%d designs)" % (out, len(best)))


def horizon_option(p):
    p.add_argument("--horizon", type=float, default=HEAT_HORIZON_MIN,
                   help="minutes to extrapolate a winding towards its maximum")


def drive_plan_option(p):
    p.add_argument("--drive-plan", default="off", choices=["off", "on"],
                   help="the walk's own drive plan (docs/WALKING.md 'Walking within the drives'): "
                   "off (default) runs the searched timing as given, on lets the walk stretch it")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)

    def common(p, base, tol):
        p.add_argument("--out", required=True)
        p.add_argument("--base", default=base, help="the scenario varied (a name or a file)")
        p.add_argument("--drives", default="dc_motor", choices=["dc_motor", "ideal"])
        p.add_argument("--drive", action="append", default=[], help="GROUP.KEY=VALUE: drive_overrides")
        drive_plan_option(p)
        p.add_argument("--set", action="append", default=[], help="PATH=VALUE: a sweep `set`")
        p.add_argument("--rounds", type=int, default=8)
        p.add_argument("--tol", type=float, default=tol, help="the search's resolution")
        p.add_argument("--jobs", type=int, default=2)
        p.add_argument("--kubir", default=os.path.join(SOURCE, "build", "kubir"))
        p.add_argument("sweep_args", nargs="*", help="after --: more `kubir sweep` options")

    p = sub.add_parser("walk", help="the fastest sustained walk")
    common(p, None, 0.04)  # the base: --base, else the --design file's, else walk_forward_ideal
    p.add_argument("--lengths", default="0.05,0.1,0.15,0.2")
    p.add_argument("--scales", default="0.5:8", help="time scale range LOW:HIGH of the base's step times")
    p.add_argument("--steps", type=int, default=8)
    p.add_argument("--design", help="a sweep file (scenarios/sweeps/drive_*.yaml): the search per point")
    horizon_option(p)
    p = sub.add_parser("thermal", help="a long walk's winding temperatures")
    common(p, "walk_forward_ideal", 0)
    p.add_argument("--length", type=float, required=True)
    p.add_argument("--scale", type=float, required=True)
    p.add_argument("--minutes", type=float, default=10, help="the walk's length (steps from the pace)")
    horizon_option(p)
    for kind, base, mx, tol in (("stairs", "stairs_%s_ideal", 0.30, 0.01), ("slope", "slope_%s_ideal", 30.0, 1.0)):
        p = sub.add_parser(kind, help="the highest stair" if kind == "stairs" else "the steepest slope")
        common(p, None, tol)
        p.add_argument("--way", choices=["up", "down"], required=True)
        p.add_argument("--max", type=float, default=mx)
        p.add_argument("--scale", type=float, default=1.0, help="time scale of the base's step times")
        p.set_defaults(base_pattern=base)
    p = sub.add_parser("turn", help="the fastest turn in place")
    common(p, "turn_in_place_ideal", 0.04)
    p.add_argument("--turn-deg", type=float, default=15)
    p.add_argument("--scales", default="0.5:8")
    p = sub.add_parser("cot", help="cost of transport against cruise speed of a walk folder")
    p.add_argument("folder")
    p = sub.add_parser("check", help="every capability row's check at its recorded figure")
    p.add_argument("rows", help="the rows file (scenarios/capability/rows.yaml)")
    p.add_argument("--out", required=True)
    p.add_argument("--long", action="store_true", help="every row at full length")
    p.add_argument("--only", help="NAME[,NAME]: only these rows")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--kubir", default=os.path.join(SOURCE, "build", "kubir"))
    p.add_argument("sweep_args", nargs="*", help="after --: more `kubir sweep` options")
    drive_plan_option(p)
    p = sub.add_parser("report", help="a walk folder's design-study page (report.html)")
    p.add_argument("folder")
    p.add_argument("--kubir", default=os.path.join(SOURCE, "build", "kubir"))
    horizon_option(p)
    p = sub.add_parser("heat", help="a walk folder's heat per design at its fastest sustained "
                       "walk's cruise (reads only)")
    p.add_argument("folder")
    p.add_argument("--csv", help="FILE: every winding of every design")
    horizon_option(p)
    a = ap.parse_args()
    if a.cmd == "cot":
        return cmd_cot(a)
    if a.cmd == "report":
        return cmd_report(a)
    if a.cmd == "heat":
        return cmd_heat(a)
    if a.cmd == "check":
        return cmd_check(a)
    if a.base is None and a.cmd in ("stairs", "slope"):
        a.base = a.base_pattern % a.way
    parse_common(a)
    if a.cmd == "walk":
        cmd_walk(a)
    elif a.cmd == "thermal":
        cmd_thermal(a)
    elif a.cmd in ("stairs", "slope"):
        cmd_terrain(a, a.cmd)
    else:
        cmd_turn(a)


if __name__ == "__main__":
    sys.exit(main())
