#!/usr/bin/python3
"""A small parameter study in a loop of kubir.run calls: KUBIR standing
(the `stand` scenario) with its body masses scaled (model_overrides.
body_mass_scale), each run's knee and thigh motor demand from its summary.
A table printed and written as CSV.

usage: PYTHONPATH=build/python /usr/bin/python3 examples/mass_study.py
           [TABLE.csv] [--duration S] [--scales 0.8,1.0,1.2]
"""

import argparse

import kubir

JOINTS = ("left_knee", "left_thigh", "left_ankle_pitch")


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("table", nargs="?", default="mass_study.csv")
    ap.add_argument("--duration", type=float, default=1.0)
    ap.add_argument("--scales", default="0.8,0.9,1.0,1.1,1.2")
    a = ap.parse_args(argv)

    # a summary has model_overrides only when they change the model
    base_mass = kubir.model_info()["total_mass_kg"]
    rows = []
    for scale in (float(s) for s in a.scales.split(",")):
        run = kubir.run("stand", duration=a.duration,
                        overrides={"model_overrides.body_mass_scale": scale})
        s = run.summary
        mass = s.get("model_overrides", {}).get("total_mass_kg", base_mass)
        rows.append([scale, mass, s["fell"]] +
                    [s["joints"][j]["peak_rated_ratio"] for j in JOINTS] +
                    [run.log["com_z"][-1]])
    head = ["body_mass_scale", "total_mass_kg", "fell"] + \
        [f"{j}_peak_rated_ratio" for j in JOINTS] + ["com_z_end_m"]
    with open(a.table, "w") as f:
        f.write(",".join(head) + "\n")
        for r in rows:
            f.write(",".join(str(v) for v in r) + "\n")
    print(" ".join(f"{h:>14.14}" for h in head))
    for r in rows:
        print(" ".join(f"{v:>14.4g}" if not isinstance(v, bool) else
                       f"{str(v):>14}" for v in r))
    print(f"-> {a.table}")
    return {"head": head, "rows": rows}


if __name__ == "__main__":
    main()
