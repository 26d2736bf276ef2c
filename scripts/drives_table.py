#!/usr/bin/env python3
"""docs/DRIVES.md's table from finished dc_motor runs.

usage: scripts/drives_table.py [--plan] OUT [OUT/NAME ...]

OUT holds one run folder per scenario (as /work/notes/run_all.sh or a loop
of `kubir run NAME --out OUT/NAME` writes them); every folder with a
summary.json whose `drives.model` is dc_motor gives one row, in name order.
Prints the Markdown table, then a line with the largest reducer input-speed
and mechanical overloads over the runs.

--plan: the walk's drive plan instead (docs/WALKING.md, "Walking within the
drives"): outcome, the time scale chosen (feasible or not, the limiting
joint and its predicted peak speed / no-load), distance, cruise speed (pelvis
x from the second double support to the last, from log.csv), the leg drive
most at its voltage line and the one most at its current limit (share of
steps), the scale search's share of the run's wall time (OUT/NAME.time, as
`/usr/bin/time -f %e -o` writes it, when present).
"""
import csv
import json
import os
import sys

HEAD = ("| scenario | outcome | distance | first limit | first voltage limit | "
        "most at voltage (share) | peak speed / n0 | hottest winding | energy | "
        "power | CoT |")


def first_limit(run):
    f = run.get("first_limit")
    if not f:
        return "none"
    return f"{f['joint']} {f['limit']} {f['time_s']:.3f} s"


def row(name, s):
    d = s["drives"]
    joints = d["joints"]
    if s.get("fell"):
        outcome = f"fell {s['fall_time']:.2f} s ({s['fall_reason']})"
    else:
        outcome = s.get("status", "?")
    volt = [(j["first_voltage_limit_s"], n) for n, j in joints.items()
            if j["first_voltage_limit_s"] is not None]
    first_volt = f"{min(volt)[1]} {min(volt)[0]:.3f} s" if volt else "none"
    most = max(joints.items(), key=lambda kv: kv[1]["voltage_limit_fraction"])
    fast = max(joints.items(), key=lambda kv: kv[1]["peak_speed_ratio"])
    dc = {n: j for n, j in joints.items() if "peak_winding_temp_c" in j}
    hot = max(dc.items(), key=lambda kv: kv[1]["peak_winding_temp_c"])
    run = d["run"]
    cot = run["cost_of_transport"]
    return (f"| `{name}` | {outcome} | {s['distance_forward_m']:.2f} | "
            f"{first_limit(run)} | {first_volt} | "
            f"{most[0]} {most[1]['voltage_limit_fraction']:.3f} | "
            f"{fast[0]} {fast[1]['peak_speed_ratio']:.2f} | "
            f"{hot[0]} {hot[1]['peak_winding_temp_c']:.1f} | "
            f"{run['electrical_energy_j']:.0f} | "
            f"{run['mean_electrical_power_w']:.0f} | "
            f"{'-' if cot is None else f'{cot:.2f}'} |")


LEG = ("waist_yaw", "waist_roll", "thigh", "knee", "ankle_pitch", "ankle_roll")
PLAN_HEAD = ("| scenario | outcome | scale (limit, peak / n0) | distance | "
             "cruise speed | most at voltage (share) | most at current "
             "limit (share) | search / run time |")


def cruise_speed(path):
    """Pelvis x speed from the second double support's start to the last's."""
    f = os.path.join(path, "log.csv")
    if not os.path.isfile(f):
        return None
    starts = []
    with open(f, newline="", encoding="utf-8") as fh:
        rows = csv.reader(fh)
        head = next(rows)
        t, x, ph = head.index("time"), head.index("qpos_0"), head.index("phase")
        last = ""
        for r in rows:
            if r[ph] == "double" and last != "double":
                starts.append((float(r[t]), float(r[x])))
            last = r[ph]
    if len(starts) < 3:
        return None
    (t0, x0), (t1, x1) = starts[1], starts[-1]
    return (x1 - x0) / (t1 - t0)


def plan_row(path, name, s):
    legs = {n: j for n, j in s["drives"]["joints"].items()
            if n.split("_", 1)[1] in LEG}
    if s.get("fell"):
        outcome = f"fell {s['fall_time']:.2f} s"
    else:
        outcome = s.get("status", "?")
    dp = s.get("drive_plan")
    if dp:
        lim = dp["limit"]
        peak = lim["speed_rpm"] / lim["no_load_rpm"]
        scale = (f"{dp['scale']:.2f}{'' if dp['feasible'] else ' (none fits)'}"
                 f" ({lim['actuator']} {lim['bound']}, {peak:.2f})")
    else:
        scale = "no plan"
    volt = max(legs.items(), key=lambda kv: kv[1]["voltage_limit_fraction"])
    cur = max(legs.items(), key=lambda kv: kv[1]["current_limit_fraction"])
    v = cruise_speed(path)
    share = "-"
    tf = path.rstrip("/") + ".time"
    if dp and os.path.isfile(tf):
        wall = float(open(tf, encoding="utf-8").read().split()[-1])
        share = f"{100 * dp['planning_wall_s'] / wall:.1f} %"
    return (f"| `{name}` | {outcome} | {scale} | "
            f"{s['distance_forward_m']:.2f} | "
            f"{'-' if v is None else f'{v:.3f}'} | "
            f"{volt[0]} {volt[1]['voltage_limit_fraction']:.3f} | "
            f"{cur[0]} {cur[1]['current_limit_fraction']:.3f} | {share} |")


def main(argv):
    plan = len(argv) > 1 and argv[1] == "--plan"
    if plan:
        argv = argv[:1] + argv[2:]
    if len(argv) < 2:
        sys.exit(__doc__)
    dirs = argv[1:]
    if len(dirs) == 1 and not os.path.exists(os.path.join(dirs[0], "summary.json")):
        dirs = [os.path.join(dirs[0], n) for n in sorted(os.listdir(dirs[0]))]
    if plan:
        print(PLAN_HEAD)
        print("|" + "---|" * 8)
        for path in dirs:
            f = os.path.join(path, "summary.json")
            if os.path.isfile(f):
                s = json.load(open(f, encoding="utf-8"))
                if s.get("drives", {}).get("model") == "dc_motor":
                    print(plan_row(path, os.path.basename(path.rstrip("/")), s))
        return
    print(HEAD)
    print("|" + "---|" * 11)
    worst = {}
    for path in dirs:
        f = os.path.join(path, "summary.json")
        if not os.path.isfile(f):
            continue
        s = json.load(open(f, encoding="utf-8"))
        if s.get("drives", {}).get("model") != "dc_motor":
            continue
        print(row(os.path.basename(path.rstrip("/")), s))
        for n, j in s["drives"]["joints"].items():
            for k, v in j["overloads"].items():
                worst.setdefault(k, (0.0, "none"))
                if v > worst[k][0]:
                    worst[k] = (v, f"{os.path.basename(path)} {n}")
    print()
    print("largest overloads [s]: " + "; ".join(
        f"{k} {v:.3f} ({where})" for k, (v, where) in sorted(worst.items())))


if __name__ == "__main__":
    main(sys.argv)
