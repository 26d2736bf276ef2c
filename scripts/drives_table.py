#!/usr/bin/env python3
"""docs/DRIVES.md's table from finished dc_motor runs.

usage: scripts/drives_table.py OUT [OUT/NAME ...]

OUT holds one run folder per scenario (as /work/notes/run_all.sh or a loop
of `kubir run NAME --out OUT/NAME` writes them); every folder with a
summary.json whose `drives.model` is dc_motor gives one row, in name order.
Prints the Markdown table, then a line with the largest reducer input-speed
and mechanical overloads over the runs.
"""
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


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    dirs = argv[1:]
    if len(dirs) == 1 and not os.path.exists(os.path.join(dirs[0], "summary.json")):
        dirs = [os.path.join(dirs[0], n) for n in sorted(os.listdir(dirs[0]))]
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
