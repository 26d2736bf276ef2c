#!/usr/bin/env python3
"""scripts/drive_demand.py's relations on made-up series (a screw drive at a
constant speed and force, by hand) and its model reader on one tiny real run
(docs/CAPABILITIES.md "What KUBIR needs for 0.4 m/s").

  tests/scripts_drive_demand_test.py KUBIR   (the `kubir` program; ctest passes it)
"""
import math
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import capability as cap  # noqa: E402
import drive_demand as dd  # noqa: E402

KUBIR = None
# the relations are closed forms: equal to rounding
EXACT = 1e-9

# a screw drive as the model writes one (SI): gear 16399.1 = 2 pi 5.8 / 2 mm x 0.9
MOTOR = {"kind": 0, "kM": 0.0302, "kn": 317.0, "R25": 0.299, "I0": 0.137, "J": 1.42e-5,
         "Rth1": 1.93, "Rth2": 4.65, "T_max": 155.0, "nominal_torque": 0.177, "max_speed": 12000}
ACT = {"joint": "left_knee_screw", "gear": 16399.1, "ctrlrange": [-0.724, 0.724],
       "drive": {"efficiency": 0.75, "model_efficiency": 0.9, "model_rotor_inertia": 1.42e-5,
                 "ambient": 25.0, "gearhead": 5.8, "screw_lead": 0.002, "current_limit": 24.0,
                 "supply_voltage": 24.0}}


def constant(v, u, n=100):
    """n samples at screw speed v [m/s], no acceleration, ctrl u"""
    return ([v] * n, [0.0] * n, [u] * n)


class Relations(unittest.TestCase):
    def test_motoring_at_a_constant_speed_by_hand(self):
        v, u = 0.01, 0.2  # 10 mm/s of screw, 0.2 N m of ctrl, both positive: motoring
        e = dd.evaluate(ACT, 1000.0, constant(v, u), MOTOR, 24.0, 24.0, 1.0)
        ratio = ACT["gear"] / 0.9
        w = ratio * v
        cur = (u * 0.9 / 0.75 + MOTOR["kM"] * MOTOR["I0"]) / MOTOR["kM"]
        self.assertAlmostEqual(e["peak_rpm"], w * 30 / math.pi, delta=EXACT)
        self.assertAlmostEqual(e["i_rms"], cur, delta=EXACT)
        self.assertAlmostEqual(e["steady_c"], cap.steady_winding(cur * cur, 0.299, 6.58),
                               delta=EXACT)
        # the voltage at the steady winding, here past its maximum: at the maximum
        self.assertGreater(e["steady_c"], MOTOR["T_max"])
        r_hot = 0.299 * (1 + cap.COPPER_ALPHA * (MOTOR["T_max"] - 25))
        volt = r_hot * cur + w / (317 * math.pi / 30)
        self.assertAlmostEqual(e["v_peak"], volt, delta=EXACT)
        self.assertEqual(e["outside_voltage"], 0.0)  # 10.3 V of 24
        tight = dd.evaluate(ACT, 1000.0, constant(v, u), MOTOR, volt * 0.99, 24.0, 1.0)
        self.assertEqual(tight["outside_voltage"], 1.0)
        low = dd.evaluate(ACT, 1000.0, constant(v, u), MOTOR, 24.0, cur * 0.99, 1.0)
        self.assertEqual((low["outside_current"], low["outside_voltage"]), (1.0, 0.0))

    def test_braking_gets_the_efficiency_the_other_way(self):
        e = dd.evaluate(ACT, 1000.0, constant(0.01, -0.2), MOTOR, 24.0, 24.0, 1.0)
        cur = (-0.2 * 0.75 * 0.9 + MOTOR["kM"] * MOTOR["I0"]) / MOTOR["kM"]
        self.assertAlmostEqual(e["i_rms"], abs(cur), delta=EXACT)

    def test_a_longer_lead_trades_speed_for_current(self):
        # k = 1/2 (twice the lead): half the motor speed, twice the torque
        # the ctrl asks at the shaft (friction aside), the same joint force
        one = dd.evaluate(ACT, 1000.0, constant(0.01, 0.2), MOTOR, 24.0, 24.0, 1.0)
        half = dd.evaluate(ACT, 1000.0, constant(0.01, 0.2), MOTOR, 24.0, 24.0, 0.5)
        self.assertAlmostEqual(half["peak_rpm"], one["peak_rpm"] / 2, delta=EXACT)
        load = 0.2 * 0.9 / 0.75 / MOTOR["kM"]
        self.assertAlmostEqual(half["i_rms"] - MOTOR["I0"], 2 * load, delta=EXACT)
        self.assertAlmostEqual(one["i_rms"] - MOTOR["I0"], load, delta=EXACT)

    def test_the_reflected_inertia_costs_torque(self):
        # at a constant acceleration with no ctrl, the design's extra armature
        # (a 10 x rotor) is the whole force: (J' - J) ratio^2 qacc / (gear)
        heavy = dict(MOTOR, J=10 * MOTOR["J"])
        series = ([0.0] * 10, [0.5] * 10, [0.0] * 10)
        e = dd.evaluate(ACT, 1000.0, series, heavy, 24.0, 24.0, 1.0)
        ratio = ACT["gear"] / 0.9
        f = 9 * MOTOR["J"] * ratio * ratio * 0.5
        shaft = f / ACT["gear"] * 0.9 / 0.75  # M w = 0 counts as motoring (src/analytic/drive.cc)
        self.assertAlmostEqual(e["i_rms"], shaft / MOTOR["kM"], delta=EXACT)

    def test_the_candidates(self):
        motors = {"A": dict(MOTOR, nominal_voltage=24.0), "B": dict(MOTOR, nominal_voltage=36.0),
                  "S": dict(MOTOR, kind=1, nominal_voltage=0.0)}
        c = list(dd.candidates("knee", "A", {"left_knee": ACT}, motors))
        # A at 24, 36, 48 V, B at 36 V (54 V is past the amplifier), no servo;
        # each with three gearheads and every lead
        self.assertEqual(len(c), 4 * len(dd.GEARHEADS) * len(dd.LEADS))
        self.assertEqual({(n, u) for n, u, *_ in c}, {("A", 24.0), ("A", 36.0), ("A", 48.0),
                                                       ("B", 36.0)})
        # the drive's own motor keeps its current limit; another gets 4 x rated / kM
        self.assertEqual({i for n, _, i, *_ in c if n == "A"}, {24.0})
        self.assertEqual({i for n, _, i, *_ in c if n == "B"}, {round(4 * 0.177 / 0.0302, 1)})


class RealRun(unittest.TestCase):
    def test_the_model_reader_takes_a_real_run(self):
        with tempfile.TemporaryDirectory() as d:
            subprocess.run([KUBIR, "run", "stand", "--duration", "0.1", "--out", d], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            acts, joints, motors = dd.read_model(os.path.join(d, "model.xml"))
            legs = [n for n in acts if dd.group_of(n)]
            self.assertEqual(len(legs), 12)
            knee = acts["left_knee"]
            self.assertEqual(knee["motor"], "RE40_148867")
            self.assertAlmostEqual(knee["drive"]["screw_lead"], 0.002, delta=EXACT)
            self.assertAlmostEqual(knee["gear"] / 0.9, 2 * math.pi * 5.8 / 0.002,
                                   delta=0.1)  # the XML's gear has 6 digits
            self.assertEqual(joints["root"][0], 0)
            self.assertGreater(joints[knee["joint"]][1], 0)  # the screw's armature
            self.assertAlmostEqual(motors["RE50_578296"]["kM"], 0.0385, delta=EXACT)
            # a standing run has no cruise: one message naming the run
            with self.assertRaises(SystemExit) as e:
                dd.read_series(d, acts, joints)
            self.assertIn(d, str(e.exception))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: scripts_drive_demand_test.py KUBIR")
    KUBIR = sys.argv.pop(1)
    unittest.main()
