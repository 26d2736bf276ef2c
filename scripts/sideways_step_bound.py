#!/usr/bin/env python3
"""A sideways push from standing in the ideal pendulum (docs/WALKING.md,
"Sideways"): the largest impulse caught by the ankle alone, and by one step
of the pushed (loaded) foot, by the step's swing time and its reach.

The linear inverted pendulum's capture point xi (lateral, from the middle of
the feet) obeys  dxi/dt = w (xi - p) + F(t) / (m w),  with p the ZMP and F
the push (J / T over T). Ideal everywhere else: the ZMP moves instantly
and anywhere in the support, less a margin. The ankle alone keeps p at the
pushed foot's outer edge; the push is caught when xi ends inside it. A
step of the pushed foot: p at the pushed foot's outer edge until the
lift-off (any time from the push's start, chosen best), then at the other
foot's inner edge for the swing (the pushed foot is in the air); caught
when xi at the touchdown lies within the landing, `reach` from the other
foot, plus the sole's half width. Since xi at any time falls as p rises,
p at its edge in each interval is the best there is.

Plain Python, no arguments needed:  scripts/sideways_step_bound.py
"""
import argparse
import math


def propagate(xi, p, f, t, a):
    """xi after t with the ZMP at p and the force f constant: the pendulum
    relaxes away from p - f / (m w^2) as exp(w t)."""
    fixed = p - f / (a.mass * a.w * a.w)
    return fixed + (xi - fixed) * math.exp(a.w * t)


def capture_point(impulse, lift, swing, a):
    """xi at the touchdown (swing None: the ankle alone, at the push's
    end, when the ZMP at the outer edge holds it if it is inside)."""
    force = impulse / a.push
    outer = a.feet + a.half - a.margin      # pushed foot's outer edge
    inner = -a.feet + a.half - a.margin     # other foot's inner edge
    if swing is None:
        return propagate(0.0, outer, force, a.push, a)
    # pieces: [0, lift) at the outer edge, [lift, lift + swing) at the
    # inner one, the push on over [0, a.push)
    cuts = sorted({0.0, min(lift, a.push), lift, a.push, lift + swing})
    xi = 0.0
    for t0, t1 in zip(cuts, cuts[1:]):
        if t1 > lift + swing:
            break
        p = outer if t0 < lift else inner
        f = force if t0 < a.push else 0.0
        xi = propagate(xi, p, f, t1 - t0, a)
    return xi


def largest(caught):
    """The largest whole N s for which caught(j) holds (monotone)."""
    lo, hi = 0, 1000
    while hi - lo > 1:
        mid = (lo + hi) // 2
        lo, hi = (mid, hi) if caught(mid) else (lo, mid)
    return lo


def ankle_limit(a):
    outer = a.feet + a.half - a.margin
    return largest(lambda j: capture_point(j, 0, None, a) <= outer)


def step_limit(swing, reach, a):
    edge = -a.feet + reach + a.half - a.margin   # the landing's outer edge
    lifts = [k * 0.005 for k in range(0, 161)]  # 0 ... 0.8 s
    return max(largest(lambda j: capture_point(j, lift, swing, a) <= edge)
               for lift in lifts)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--mass", type=float, default=92.0, help="kg")
    ap.add_argument("--com-height", type=float, default=1.03,
                    help="m (KUBIR standing: 1.03)")
    ap.add_argument("--feet", type=float, default=0.10,
                    help="sole points at +-this from the middle [m]")
    ap.add_argument("--half", type=float, default=0.08,
                    help="sole half width [m]")
    ap.add_argument("--margin", type=float, default=0.02,
                    help="ZMP margin inside the sole (balance.zmp_margin) [m]")
    ap.add_argument("--push", type=float, default=0.2, help="push duration [s]")
    a = ap.parse_args()
    a.w = math.sqrt(9.81 / a.com_height)
    ankle = ankle_limit(a)
    print(f"ideal pendulum, COM {a.com_height} m, w {a.w:.2f} 1/s, "
          f"ZMP margin {a.margin} m")
    print(f"ankle alone: {ankle} N s")
    swings = (0.5, 0.4, 0.3, 0.25, 0.2, 0.15)
    print("one step of the pushed foot, largest impulse caught [N s] "
          "(x the ankle's):")
    print("reach \\ swing " + " ".join(f"{s:>11.2f} s" for s in swings))
    for reach in (0.45, 0.6):
        cells = []
        for s in swings:
            j = step_limit(s, reach, a)
            cells.append(f"{j:>5d} ({j / ankle:.2f})")
        print(f"{reach:>5.2f} m      " + " ".join(f"{c:>13}" for c in cells))


if __name__ == "__main__":
    main()
