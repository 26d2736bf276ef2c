#!/usr/bin/env python3
"""What a walk asks of each drive, and which drive designs cover it (issue 28).

  scripts/drive_demand.py RUN_DIR [--groups thigh,knee,...] [--out FILE.csv] [--top N]

RUN_DIR is a finished run (log.csv, summary.json, model.xml), usually the walk on
`drives: ideal`: the torque its actuators gave is what the walk needs. Over the run's
cruise (scripts/capability.py's: the third to the second-to-last lift-off) each
actuator's demand is carried to the motor shaft of every candidate design of its drive
group, with the same relations as the drive model (src/sim/drive_model.cc,
src/analytic/drive.cc):

  ratio' = k ratio, k = (gearhead' / gearhead) (lead / lead')   motor rad per joint unit
  w'     = ratio' qvel                                          motor speed [rad/s]
  f      = gear ctrl + (armature' - armature) qacc              joint-space force the walk
                                                                 needs (ideal: gear ctrl)
  armature' = armature k^2 + (J' - J_model) ratio'^2            the design's reflected inertia
  u'     = f / (k gear)                                         its ctrl
  M      = u' eta_model / eta (motoring, u' w' >= 0), u' eta eta_model (braking)
  I      = (M + kM I0 sign(w')) / kM,  V = R(T) I + w' / kw     the current and the voltage

The design covers a sample when |I| <= its current limit and |V| <= its supply; its
winding heat is the steady state of the cruise's mean I^2 (MOTORS.md §6, R rising with
the winding temperature; 'inf': no steady state). The candidates: every DC motor of
model/motors.csv, at its nominal voltage or a higher supply up to the amplifier's 50 V,
the current limit 4 x its continuous torque / kM (the model's peak factor) unless it is
the drive's own motor (then its own limit), the GP 32 one-stage gearheads (3.7, 4.8, 5.8)
and, on the screws, leads of 2-16 mm. A necessary condition, not a walk: the demand is
the ideal walk's, and a design's drive changes how the walk goes; every design this
finds must be run on `drives: dc_motor` (scripts/capability.py walk, thermal).
"""
import argparse
import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import capability  # noqa: E402  (the cruise, the catalogue, the steady winding)

# the maxon ADS 50/5 amplifier's supply range tops at 50 V [F] (MOTORS.md §6)
AMPLIFIER_MAX_V = 50.0
# a new motor's amplifier current limit: this x its continuous torque / kM
# (scripts/gen_model.py PEAK_FACTOR, the model's rule for every DC drive)
PEAK_FACTOR = 4.0
# the GP 32 one-stage ratios of the catalogue (MOTORS.md §4 [F]), and KUBIR's leads to try [m]
GEARHEADS = (3.7, 4.8, 5.8)
LEADS = (0.002, 0.003, 0.004, 0.005, 0.006, 0.008, 0.010, 0.012, 0.016)
# the supplies tried: the motor's nominal voltage times these, up to AMPLIFIER_MAX_V
SUPPLY_FACTORS = (1.0, 1.5, 2.0)
# a design covers the walk when at most this share of the cruise's samples lies
# outside its envelope (the ideal walk's torque peaks of one log period, which the
# walk's feedback absorbs; the sustained dc_motor walks of docs/CAPABILITIES.md spend
# up to 9 % of their steps at a voltage line, so this is the stricter side)
OUTSIDE_MAX_SHARE = 0.01
# and when its steady winding temperature stays this far below its maximum [K]
# (the ideal walk's currents are not the dc_motor walk's: a margin for the difference)
THERMAL_MARGIN_K = 10.0
GROUPS = ("thigh", "knee", "ankle_pitch", "waist_roll", "ankle_roll", "waist_yaw")
MOTOR_FIELDS = ("kind", "nominal_voltage", "kM", "kn", "R25", "I0", "J", "Rth1", "Rth2",
                "tau_w", "tau_m", "T_max", "nominal_torque", "max_speed", "servo_torque",
                "servo_speed")
DRIVE_FIELDS = ("supply_voltage", "current_limit", "ambient", "efficiency", "model_efficiency",
                "gearhead", "screw_lead", "model_rotor_inertia", "stage_torque_factor",
                "stage_torque_rating", "feed_force_intermittent", "axial_load_dynamic",
                "max_input_speed", "reducer_max_input_speed")
DOFS = {"free": 6, "ball": 3, "hinge": 1, "slide": 1}
RPM = 30.0 / math.pi


def read_model(path):
    """the run's model.xml: per actuator its joint, gear, drive data and motor
    name; per joint its dof address and armature; the catalogue motors"""
    root = ET.parse(path).getroot()
    custom = root.find("custom")
    numeric = {n.get("name"): [float(x) for x in n.get("data").split()]
               for n in custom.iter("numeric")}
    text = {n.get("name"): n.get("data") for n in custom.iter("text")}
    motors = {k[len("motor/"):]: dict(zip(MOTOR_FIELDS, v)) for k, v in numeric.items()
              if k.startswith("motor/")}
    dof, joints = 0, {}
    for j in root.find("worldbody").iter():
        if j.tag not in ("joint", "freejoint"):
            continue
        kind = "free" if j.tag == "freejoint" else j.get("type", "hinge")
        joints[j.get("name")] = (dof, float(j.get("armature", 0)))
        dof += DOFS[kind]
    acts = {}
    for a in root.find("actuator"):
        name = a.get("name")
        if "drive/" + name not in numeric:
            continue
        acts[name] = {"joint": a.get("joint"), "gear": float(a.get("gear", "1").split()[0]),
                      "ctrlrange": [float(x) for x in a.get("ctrlrange").split()],
                      "drive": dict(zip(DRIVE_FIELDS, numeric["drive/" + name])),
                      "motor": text["drive_motor/" + name]}
    return acts, joints, motors


def group_of(actuator):
    for g in GROUPS:
        if actuator in ("left_" + g, "right_" + g):
            return g
    return None


def read_series(run, acts, joints):
    """time, and per actuator (qvel, qacc, ctrl) over the cruise"""
    cols = ["qvel_%d" % joints[a["joint"]][0] for a in acts.values()]
    log = capability.read_log(os.path.join(run, "log.csv"),
                              extra=tuple(n + "_ctrl" for n in acts) + tuple(cols))
    c = capability.cruise(log)
    if c is None:
        sys.exit("drive_demand.py: %s: no cruise (too few lift-offs)" % run)
    t0, t1, i0, i1 = c
    t = log["time"][i0:i1]
    dt = log["time"][1] - log["time"][0]
    series = {}
    for name, a in acts.items():
        v = log["qvel_%d" % joints[a["joint"]][0]]
        acc = [(v[i + 1] - v[i - 1]) / (2 * dt) for i in range(i0, i1)]
        series[name] = (v[i0:i1], acc, log[name + "_ctrl"][i0:i1])
    dx = log["qpos_0"][i1] - log["qpos_0"][i0]
    return t, series, dx / (t1 - t0)


def evaluate(a, arm0, series, m, supply, i_lim, k):
    """one actuator on one design: the figures over the cruise"""
    d = a["drive"]
    gear, eta, eta_m = a["gear"], d["efficiency"], d["model_efficiency"]
    ratio = k * gear / eta_m
    kM, kw, i0 = m["kM"], m["kn"] * math.pi / 30.0, m["I0"]
    arm = arm0 * k * k + (m["J"] - d["model_rotor_inertia"]) * ratio * ratio
    t_max, amb = m["T_max"], d["ambient"]
    # the voltage check at the winding's steady temperature (or its maximum)
    vel, acc, ctrl = series
    n = len(vel)
    i2 = 0.0
    currents, speeds = [], []
    lo, hi = a["ctrlrange"]
    clamped = 0
    for v, q2, u in zip(vel, acc, ctrl):
        clamped += u <= lo or u >= hi
        f = gear * u + (arm - arm0) * q2
        u_design = f / (k * gear)
        w = ratio * v
        shaft = u_design * eta_m / eta if u_design * w >= 0 else u_design * eta * eta_m
        cur = (shaft + kM * i0 * max(-1.0, min(1.0, w))) / kM
        currents.append(cur)
        speeds.append(w)
        i2 += cur * cur
    i2 /= n
    t_ss = capability.steady_winding(i2, m["R25"], m["Rth1"] + m["Rth2"], amb)
    r_hot = m["R25"] * (1 + capability.COPPER_ALPHA * (min(t_ss, t_max) - capability.AMBIENT))
    out_v = out_i = 0
    v_need = []
    for cur, w in zip(currents, speeds):
        volt = r_hot * cur + w / kw
        v_need.append(abs(volt))
        out_i += abs(cur) > i_lim
        out_v += abs(volt) > supply and abs(cur) <= i_lim
    v_need.sort()
    return {"peak_rpm": max(abs(w) for w in speeds) * RPM,
            "i_rms": math.sqrt(i2), "i_peak": max(abs(c) for c in currents),
            "steady_c": t_ss, "t_max": t_max,
            "outside_current": out_i / n, "outside_voltage": out_v / n,
            "v99": v_need[int(0.99 * (n - 1))], "v_peak": v_need[-1],
            "ideal_clamped": clamped / n}


def candidates(group, own, acts, motors):
    """(label, motor name, supply, current limit, gearhead, lead) of a group"""
    a = next(v for k, v in acts.items() if group_of(k) == group)
    d = a["drive"]
    screw = d["screw_lead"] > 0
    for name, m in sorted(motors.items()):
        if m["kind"] != 0:
            continue
        for f in SUPPLY_FACTORS:
            u = m["nominal_voltage"] * f
            if u > AMPLIFIER_MAX_V + 1e-9:
                continue
            i_lim = d["current_limit"] if name == own else round(
                PEAK_FACTOR * m["nominal_torque"] / m["kM"], 1)
            for gh in GEARHEADS:
                for lead in (LEADS if screw else (0.0,)):
                    yield name, u, i_lim, gh, lead


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run")
    p.add_argument("--groups", default=",".join(GROUPS))
    p.add_argument("--out", help="every design's figures as CSV")
    p.add_argument("--top", type=int, default=6, help="covering designs listed per group")
    a = p.parse_args()
    acts, joints, motors = read_model(os.path.join(a.run, "model.xml"))
    t, series, speed = read_series(a.run, acts, joints)
    print("%s: cruise %.3f m/s over %.2f s (%d samples)" % (a.run, speed, t[-1] - t[0], len(t)))
    rows = []
    for g in a.groups.split(","):
        names = [n for n in acts if group_of(n) == g]
        if not names:
            sys.exit("drive_demand.py: no actuator of group '%s'" % g)
        own = acts[names[0]]["motor"]
        d0 = acts[names[0]]["drive"]
        for mname, u, i_lim, gh, lead in candidates(g, own, acts, motors):
            m = motors[mname]
            k = gh / d0["gearhead"] * (d0["screw_lead"] / lead if lead > 0 else 1.0)
            sides = []
            for n in names:
                e = evaluate(acts[n], joints[acts[n]["joint"]][1], series[n], m, u, i_lim, k)
                e["side"] = n
                sides.append(e)
            # the worse side: the larger share outside the envelope, then the hotter
            e = max(sides, key=lambda s: (s["outside_current"] + s["outside_voltage"],
                                          s["steady_c"]))
            own_design = (mname == own and abs(u - d0["supply_voltage"]) < 1e-9
                          and gh == d0["gearhead"] and (lead == d0["screw_lead"] or lead == 0))
            covers = (e["outside_current"] + e["outside_voltage"] <= OUTSIDE_MAX_SHARE
                      and e["steady_c"] <= e["t_max"] - THERMAL_MARGIN_K
                      and e["peak_rpm"] <= m["max_speed"])
            rows.append({"group": g, "motor": mname, "supply_v": u, "current_limit_a": i_lim,
                         "gearhead": gh, "lead_mm": lead * 1e3, "own": own_design,
                         "covers": covers, **e,
                         "max_speed_rpm": m["max_speed"]})
    head = ["group", "motor", "supply_v", "current_limit_a", "gearhead", "lead_mm", "own",
            "covers", "side", "peak_rpm", "max_speed_rpm", "i_peak", "i_rms", "steady_c",
            "t_max", "outside_current", "outside_voltage", "v99", "v_peak", "ideal_clamped"]
    if a.out:
        with open(a.out + ".partial", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(head)
            for r in rows:
                w.writerow([("%.4g" % r[h]) if isinstance(r[h], float) else r[h] for h in head])
        os.replace(a.out + ".partial", a.out)

    def line(r):
        return ("  %-14s %4.0f V %5.1f A  1:%-4g %5s  peak %6.0f rpm (max %5.0f)  I rms %5.2f A"
                "  steady %6.1f C (max %3.0f)  outside: current %5.1f %% voltage %5.1f %%"
                "  V99 %5.1f  ideal clamp %4.1f %%" % (
                    r["motor"], r["supply_v"], r["current_limit_a"], r["gearhead"],
                    ("%.0f mm" % r["lead_mm"]) if r["lead_mm"] else "", r["peak_rpm"],
                    r["max_speed_rpm"], r["i_rms"], r["steady_c"], r["t_max"],
                    100 * r["outside_current"], 100 * r["outside_voltage"], r["v99"],
                    100 * r["ideal_clamped"]))
    for g in a.groups.split(","):
        rs = [r for r in rows if r["group"] == g]
        own = [r for r in rs if r["own"]]
        print("%s (%s):" % (g, own[0]["side"].replace("left_", "").replace("right_", "")
                            if own else g))
        for r in own:
            print(" as built:" + line(r)[1:])
        ok = [r for r in rs if r["covers"]]
        ok.sort(key=lambda r: (not r["motor"] == own[0]["motor"] if own else 0,
                               r["supply_v"] > (own[0]["supply_v"] if own else 0),
                               r["gearhead"] != (own[0]["gearhead"] if own else 0),
                               r["steady_c"]))
        print(" %d of %d designs cover it%s" % (len(ok), len(rs), ":" if ok else ""))
        for r in ok[:a.top]:
            print(line(r))
        if not ok:
            best = min(rs, key=lambda r: (r["outside_current"] + r["outside_voltage"]
                                          + max(0, r["steady_c"] - r["t_max"]) / 100))
            print(" closest:" + line(best)[1:])


if __name__ == "__main__":
    main()
