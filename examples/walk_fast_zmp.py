#!/usr/bin/python3
"""walk_fast_ideal from Python: the model ZMP against the support polygon, and
the knee's operating points (motor torque against joint rate, the rated
torque marked), plotted with matplotlib into a PNG.

usage: PYTHONPATH=build/python /usr/bin/python3 examples/walk_fast_zmp.py
           [OUT.png] [--duration S]
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # no display: a file
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import kubir  # noqa: E402

ZMP_MARGIN = 0.01  # [m] the walk's target margin (docs/WALKING.md)


def inside(point, polygon):
    """True when `point` is inside the convex `polygon` (vertices in
    order, NaN rows dropped) or on its edge."""
    p = polygon[~np.isnan(polygon[:, 0])]
    if len(p) < 3:
        return False
    edges = np.roll(p, -1, axis=0) - p
    rel = point - p
    cross = edges[:, 0] * rel[:, 1] - edges[:, 1] * rel[:, 0]
    return bool(np.all(cross >= 0) or np.all(cross <= 0))


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("png", nargs="?", default="walk_fast_zmp.png")
    ap.add_argument("--duration", type=float, default=None)
    a = ap.parse_args(argv)

    run = kubir.run("walk_fast_ideal", duration=a.duration, support_polygon=True)
    log, poly = run.log, run.support_polygon
    t = log["time"]
    zmp = np.column_stack([log["zmp_x"], log["zmp_y"]])
    single = (log["left_contact"] + log["right_contact"]) == 1
    # the runner's signed margin and our own point-in-polygon test agree
    ours = np.array([inside(zmp[i], poly[i]) for i in range(len(t))])
    agree = np.mean(ours[single] == (log["zmp_margin"][single] >= 0))

    fig, ax = plt.subplots(1, 3, figsize=(16, 5))
    for i in np.flatnonzero(single)[::40]:  # some single-support polygons
        p = poly[i][~np.isnan(poly[i][:, 0])]
        ax[0].fill(p[:, 0], p[:, 1], alpha=0.15, color="tab:blue")
    ax[0].plot(zmp[:, 0], zmp[:, 1], "k-", lw=0.8, label="model ZMP")
    ax[0].set(xlabel="x [m]", ylabel="y [m]", aspect="equal",
              title="ZMP and single-support polygons")
    ax[0].legend()
    ax[1].plot(t, log["zmp_margin"] * 100, lw=0.8)
    ax[1].axhline(ZMP_MARGIN * 100, color="r", ls="--", label="1 cm")
    ax[1].set(xlabel="t [s]", ylabel="ZMP margin [cm] (< 0: outside)",
              title="ZMP inside the support polygon")
    ax[1].legend()
    for side, c in (("left", "tab:blue"), ("right", "tab:orange")):
        tau = log[f"{side}_knee_motor_tau"]
        ratio = log[f"{side}_knee_rated_ratio"]
        ax[2].plot(log[f"{side}_knee_qd"], tau, ".", ms=2, color=c,
                   label=f"{side} knee")
    loaded = np.abs(tau) > 1e-6
    rated = float(np.median(np.abs(tau[loaded]) / ratio[loaded]))
    for r in (rated, -rated):
        ax[2].axhline(r, color="r", ls="--")
    ax[2].set(xlabel="knee joint rate [rad/s]", ylabel="motor torque [N m]",
              title=f"knee operating points (rated {rated:.2f} N m)")
    ax[2].legend()
    fig.tight_layout()
    fig.savefig(a.png, dpi=80)
    s = run.summary
    print(f"walk_fast: {s['sim_time']:.2f} s, {s['distance_forward_m']:.2f} m"
          f", ZMP >= 1 cm inside for "
          f"{s['zmp_inside_fraction']:.3f} of single support; "
          f"point-in-polygon agrees with the margin's sign on {agree:.4f} of "
          f"single-support samples; knee rated torque {rated:.3f} N m -> "
          f"{a.png}")
    return {"agree": agree, "rated": rated, "run": run}


if __name__ == "__main__":
    main()
