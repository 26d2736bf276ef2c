#!/usr/bin/env python3
"""scripts/capability.py's logic: the bisection on a stub, the cruise from a
made-up log, the sustained-walk criterion on made-up summaries, and the
readers on one tiny real run (docs/CAPABILITIES.md).

  tests/scripts_capability_test.py KUBIR   (the `kubir` program; ctest passes it)
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import capability as cap  # noqa: E402

KUBIR = None
# the replay's Euler steps of 1e-3 tau_w against the one-piece run's [K]
REPLAY_TOLERANCE_K = 0.05


class Bisection(unittest.TestCase):
    def stub(self, thresholds, calls):
        """ok when the value is on the easy side of the cell's threshold"""
        def run_round(r, todo):
            calls.append([(c.key, v) for c, v in todo])
            out = []
            for c, v in todo:
                t = thresholds[c.key]
                ok = v >= t if c.hard < c.easy else v <= t
                out.append((ok, {"v": v}))
            return out
        return run_round

    def test_time_scale_cells_converge_together(self):
        # two walk cells (step lengths) with the limit at scale 2.3 and 5.1
        thresholds = {0.1: 2.3, 0.2: 5.1}
        cells = [cap.Cell(k, easy=8, hard=0.5, tol=0.04, log=True) for k in thresholds]
        calls = []
        rounds = cap.search(cells, self.stub(thresholds, calls), 20)
        for c in cells:
            t = thresholds[c.key]
            self.assertGreaterEqual(c.good, t)
            self.assertLess(c.bad, t)
            self.assertLessEqual(c.good / c.bad, 1.04 + 1e-9)
            self.assertTrue(c.verdict().startswith("limit between"))
        # round 0 and 1 run both ends of every cell, then one value per open
        # cell per round: log2(log(16) / log(1.04)) ~ 6 halvings
        self.assertEqual(calls[0], [(0.1, 8), (0.2, 8)])
        self.assertEqual(calls[1], [(0.1, 0.5), (0.2, 0.5)])
        self.assertLessEqual(rounds, 2 + 7)
        self.assertTrue(all(len(r) <= 2 for r in calls))

    def test_absolute_cell_and_its_ends(self):
        # a stair: ok up to 0.12 m, 1 cm resolution
        c = cap.Cell("up", easy=0.02, hard=0.30, tol=0.01)
        cap.search([c], self.stub({"up": 0.12}, []), 20)
        self.assertLessEqual(c.good, 0.12)
        self.assertGreater(c.bad, 0.12)
        self.assertLessEqual(c.bad - c.good, 0.01 + 1e-9)
        # the easy end not ok: one run, no limit
        calls = []
        e = cap.Cell("up", easy=0.02, hard=0.30, tol=0.01)
        cap.search([e], self.stub({"up": 0.01}, calls), 20)
        self.assertEqual(len(calls), 1)
        self.assertIsNone(e.good)
        self.assertTrue(e.verdict().startswith("none ok"))
        # the hard end ok: two runs, the limit past the range
        calls = []
        h = cap.Cell("up", easy=0.02, hard=0.30, tol=0.01)
        cap.search([h], self.stub({"up": 0.5}, calls), 20)
        self.assertEqual(len(calls), 2)
        self.assertEqual(h.good, 0.30)
        self.assertIn("past it", h.verdict())
        # out of rounds after the easy end: not "past it"
        r = cap.Cell("up", easy=0.02, hard=0.30, tol=0.01)
        cap.search([r], self.stub({"up": 0.5}, []), 1)
        self.assertIn("rounds ended before the hard end", r.verdict())


def made_up_log(speed, period, steps, bounce):
    """a walk at `speed`: double support then single support each step, each
    touchdown with a 10 ms bounce when `bounce`"""
    dt = 0.005
    log = {k: [] for k in ("time", "qpos_0", "qpos_3", "qpos_6", "left_contact", "right_contact")}
    t = 0.0
    end = (steps + 2) * period
    while t < end:
        phase = (t % period) / period
        step = int(t // period)
        single = 1 <= step <= steps and phase >= 0.4
        # the landing foot bounces once, 10 ms after touchdown
        bounced = bounce and step >= 2 and 0.02 <= phase * period < 0.03
        left = 1 if not single or step % 2 == 0 else 0
        right = 1 if not single or step % 2 == 1 else 0
        if bounced:
            left, right = (1, 0) if step % 2 else (0, 1)
        log["time"].append(t)
        log["qpos_0"].append(speed * t)
        log["qpos_3"].append(1.0)
        log["qpos_6"].append(0.0)
        log["left_contact"].append(left)
        log["right_contact"].append(right)
        t = round(t + dt, 9)
    return log


class Cruise(unittest.TestCase):
    def test_cruise_speed_of_a_made_up_walk(self):
        log = made_up_log(0.12, 1.5, 8, bounce=True)
        # the bounces are no steps: 8 single supports
        self.assertEqual(len(cap.lift_offs(log)), 8)
        t0, t1, i0, i1 = cap.cruise(log)
        self.assertAlmostEqual((log["qpos_0"][i1] - log["qpos_0"][i0]) / (t1 - t0), 0.12, places=9)
        # whole steps: from the third lift-off to the second-to-last
        self.assertAlmostEqual(t1 - t0, 4 * 1.5, places=6)

    def test_too_few_steps_have_no_cruise(self):
        self.assertIsNone(cap.cruise(made_up_log(0.1, 1.0, 3, bounce=False)))


def summary(**kw):
    s = {"status": "completed", "fell": False, "fall_time": None, "distance_forward_m": 1.6,
         "zmp_inside_planned_single_support_fraction": 0.99,
         "drives": {"run": {}, "joints": {
             "left_knee": {"voltage_limit_fraction": 0.2, "current_limit_fraction": 0.0,
                           "peak_winding_temp_c": 40.0, "winding_temp_margin_c": 115.0}}}}
    s.update(kw)
    return s


class Sustained(unittest.TestCase):
    def judge(self, s):
        return cap.judge_walk(s, made_up_log(0.1, 1.6, 8, bounce=False), 8 * 0.2)

    def test_what_a_sustained_walk_needs(self):
        ok, info = self.judge(summary())
        self.assertTrue(ok, info["reason"])
        self.assertAlmostEqual(info["cruise_mps"], 0.1, places=9)
        fell = summary(fell=True, fall_time=6.7, fall_reason="pelvis below 0.6 m")
        for s, why in ((fell, "fell 6.70 s"),
                       (summary(distance_forward_m=1.0), "walked 1.000 m of 1.600 m"),
                       (summary(zmp_inside_planned_single_support_fraction=0.97), "ZMP inside 0.97"),
                       (summary(status="failed", error="diverged"), "run failed")):
            ok, info = self.judge(s)
            self.assertFalse(ok)
            self.assertIn(why, info["reason"])
        hot = summary()
        hot["drives"]["joints"]["left_knee"].update(peak_winding_temp_c=155.0, winding_temp_margin_c=0.0)
        ok, info = self.judge(hot)
        self.assertFalse(ok)
        self.assertIn("winding left_knee at 155.0 C", info["reason"])


class SteadyWinding(unittest.TestCase):
    def test_steady_state_solves_the_two_node_balance(self):
        # RE 40: R 0.299 ohm, Rth 1.93 + 4.65 K/W, 6 A continuous
        t = cap.steady_winding(36.0, 0.299, 6.58)
        r = 0.299 * (1 + cap.COPPER_ALPHA * (t - 25))
        self.assertAlmostEqual(t, cap.AMBIENT + 6.58 * r * 36.0, places=9)
        # near the catalogue's continuous current the winding nears 155 C
        self.assertGreater(t, 110)
        self.assertLess(t, 155)
        # no current, ambient; past thermal runaway, no steady state
        self.assertEqual(cap.steady_winding(0.0, 0.299, 6.58), cap.AMBIENT)
        self.assertEqual(cap.steady_winding(1e4, 0.299, 6.58), math.inf)


class ThermalWalk(unittest.TestCase):
    RE40 = {"Rth1": 1.93, "Rth2": 4.65, "tau_w": 42.8, "tau_m": 809, "T_max": 155}

    def test_network_settles_at_the_steady_state(self):
        # 6 A for 3 h (13 housing time constants): the winding at the
        # two-node balance
        th = cap.Thermal(self.RE40, 0.299)
        th.advance(36.0, 3 * 3600)
        # explicit Euler at 1e-3 of tau_w, settled to e^-13 of the rise
        settled = 1e-3 * (cap.steady_winding(36.0, 0.299, 6.58) - cap.AMBIENT)
        self.assertAlmostEqual(th.tw, cap.steady_winding(36.0, 0.299, 6.58), delta=settled)

    def test_minutes_to_the_maximum(self):
        # 10 A (steady state far above 155 C): the replay of a constant-current
        # log, then the same current on; at no current never
        times = [0.01 * k for k in range(6001)]
        at, replayed = cap.minutes_to_max(self.RE40, 0.299, times, [10.0] * len(times), 100.0,
                                          60.0, 120)
        self.assertIsNotNone(at)
        self.assertGreater(at, 1.0)
        self.assertLess(replayed, 155)
        th = cap.Thermal(self.RE40, 0.299)
        th.advance(100.0, 60.0)
        # the replay steps the log's 10 ms rows, the network its own 43 ms
        self.assertAlmostEqual(replayed, th.tw, delta=0.05)
        # the same run continued in one piece reaches 155 C at that minute
        th2 = cap.Thermal(self.RE40, 0.299)
        th2.advance(100.0, at * 60 - 10.0)
        self.assertLess(th2.tw, 155)
        th2.advance(100.0, 10.0)
        self.assertGreaterEqual(th2.tw, 155 - 0.05)
        none, _ = cap.minutes_to_max(self.RE40, 0.299, times, [0.0] * len(times), 0.0, 60.0, 120)
        self.assertIsNone(none)

    def test_steps_of_a_ten_minute_walk(self):
        class A:
            minutes = 10
        # walk_fast slowed 3.437 x: 2.062 s a step, 290 steps + the closing one
        self.assertEqual(cap.thermal_steps(A, 2.062345), 290)
        self.assertGreaterEqual((cap.thermal_steps(A, 2.062345) + 1) * 2.062345, 600)
        A.minutes = 60
        with self.assertRaises(SystemExit):
            cap.thermal_steps(A, 2.0)


def made_up_heat_run(folder, amps, hot_at=None):
    """a run folder with made_up_log's walk (8 steps of 1.5 s) and per joint
    of `amps` (joint -> cruise current [A]) an RE 40 (R 0.299 ohm, max
    155 C) carrying no current before the cruise, `amps` in it and 20 A
    after (the closing step: outside the cruise's mean); the logged winding
    at ambient, but for `hot_at`'s joint at its maximum from hot_at[1] s;
    returns the log and the cruise"""
    log = made_up_log(0.1, 1.5, 8, bounce=False)
    c = cap.cruise(log)
    t = log["time"]
    joints = {}
    for j, amp in amps.items():
        log[j + "_current"] = [0.0 if k < c[2] else amp if k < c[3] else 20.0 for k in range(len(t))]
        hot = hot_at and hot_at[0] == j
        log[j + "_winding_temp"] = [160.0 if hot and tk >= hot_at[1] else cap.AMBIENT for tk in t]
        peak = max(log[j + "_winding_temp"])
        joints[j] = {"motor": "RE40_148867", "resistance_ohm": 0.299, "peak_winding_temp_c": peak,
                     "winding_temp_margin_c": 155.0 - peak}
    os.makedirs(folder, exist_ok=True)
    cap.write_csv(os.path.join(folder, "log.csv"), list(log), zip(*log.values()))
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump({"drives": {"joints": joints}}, f)
    return log, c


class CruiseHeat(unittest.TestCase):
    RE40 = ThermalWalk.RE40
    RTH = 1.93 + 4.65

    def balance(self, t, i2):
        """the steady state's two-node balance T = Ta + Rth R(T) I^2"""
        self.assertAlmostEqual(t, cap.AMBIENT + self.RTH * 0.299 * (1 + cap.COPPER_ALPHA * (t - 25))
                               * i2, places=9)

    def test_heat_at_the_cruise_of_a_made_up_walk(self):
        # the knee at 7 A in the cruise: steady state above 155 C, reached in
        # minutes (the housing's 809 s), after the log; the ankle at 3 A holds
        with tempfile.TemporaryDirectory() as d:
            log, (t0, t1, _, _) = made_up_heat_run(d, {"left_knee": 7.0, "left_ankle_pitch": 3.0})
            heat = cap.run_heat(d, 120)
            self.assertEqual([h["joint"] for h in heat], ["left_knee", "left_ankle_pitch"])
            knee, ankle = heat
            # the cruise's currents only: 49 A^2, not the closing step's 400
            self.balance(knee["steady_c"], 49.0)
            self.balance(ankle["steady_c"], 9.0)
            self.assertGreater(knee["steady_c"], 155)
            self.assertLess(ankle["steady_c"], 155)
            self.assertIsNone(ankle["extrapolated_min"])
            self.assertIsNone(knee["in_log_min"])
            # the network idle until the cruise, then 7 A from then on: the
            # same as one run at 7 A from t0, to the extrapolation's 10 s step
            at = knee["extrapolated_min"] * 60 - t0
            self.assertGreater(at, t1 - t0)
            th = cap.Thermal(self.RE40, 0.299)
            th.advance(49.0, at - 10.0)
            self.assertLess(th.tw, 155)
            th.advance(49.0, 10.0)
            self.assertGreaterEqual(th.tw, 155 - REPLAY_TOLERANCE_K)
            self.assertEqual(cap.cruise_heat(d, 120), ["left_knee %.1f" % knee["steady_c"],
                                                       "left_knee %.2f" % knee["extrapolated_min"]])
            # not within a horizon shorter than that; no current at all holds
            self.assertEqual(cap.cruise_heat(d, 1)[1], "left_knee > 1")
        with tempfile.TemporaryDirectory() as d:
            made_up_heat_run(d, {"left_knee": 0.0, "left_ankle_pitch": 3.0})
            self.assertEqual(cap.cruise_heat(d, 120)[1], "holds")
            self.assertTrue(cap.cruise_heat(d, 120)[0].startswith("left_ankle_pitch "))

    def test_a_winding_at_its_maximum_in_the_log_comes_first(self):
        with tempfile.TemporaryDirectory() as d:
            made_up_heat_run(d, {"left_knee": 7.0, "right_knee": 0.0}, hot_at=("right_knee", 9.0))
            heat = {h["joint"]: h for h in cap.run_heat(d, 120)}
            self.assertAlmostEqual(heat["right_knee"]["in_log_min"], 9.0 / 60, places=9)
            self.assertEqual(cap.cruise_heat(d, 120)[1], "right_knee 0.15")

    def test_the_tables_own_heat_columns_come_first(self):
        # a walk_limits.csv row with the heat columns: those, no log read
        row = {"cruise_hottest_steady_c": "left_thigh inf", "cruise_first_at_max_min": "holds"}
        self.assertEqual(cap.design_heats("nowhere", [row], [], [], {("a",): row, ("b",): None}, 120),
                         {("a",): ["left_thigh inf", "holds"], ("b",): ["", ""]})

    def test_runs_without_a_cruise_or_a_log(self):
        with tempfile.TemporaryDirectory() as d:
            self.assertTrue(cap.cruise_heat(d, 120)[0].startswith("no log"))
            # a study read elsewhere: the folder's round_NN tail under the walk folder
            run = os.path.join(d, "round_01", "runs", "0003")
            os.makedirs(run)
            self.assertEqual(cap.resolve_run_folder(d, os.path.join("out", "x", "round_01", "runs",
                                                                    "0003")), run)


class Rows(unittest.TestCase):
    ROWS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenarios",
                        "capability", "rows.yaml")

    def test_the_shipped_rows_and_their_runs(self):
        rows = cap.read_rows(self.ROWS)
        names = [r["name"] for r in rows]
        self.assertEqual(len(names), len(set(names)))
        for r in rows:
            for long in (False, True):
                checks = cap.row_checks(r, long)
                self.assertGreater(len(checks), 0, r["name"])
                for label, point, judge in checks:
                    self.assertTrue(callable(judge))
        # the 10-minute walk: 290 steps at full length, its short check 7
        th = next(r for r in rows if r["kind"] == "thermal")
        (_, long_point, _), = cap.row_checks(th, True)
        (_, short_point, _), = cap.row_checks(th, False)
        self.assertEqual(long_point[cap.GAIT + "steps"], 290)
        self.assertEqual(short_point[cap.GAIT + "steps"], 7)
        # a push row: one run per direction, the impulse along it
        push = next(r for r in rows if r["kind"] == "push")
        impulses = [p["disturbances[0].impulse"] for _, p, _ in cap.row_checks(push, False)]
        self.assertIn([0, -push["figure"]["impulse"]["-y"], 0], impulses)

    def write(self, text):
        d = tempfile.mkdtemp()
        path = os.path.join(d, "rows.yaml")
        with open(path, "w") as f:
            f.write(text)
        return path

    def refused(self, text):
        """the one message (stderr) of a refused rows file"""
        path = self.write(text)
        r = subprocess.run([sys.executable, os.path.join(cap.HERE, "capability.py"), "check", path,
                            "--out", os.path.dirname(path)], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertEqual(r.stdout, "")
        return r.stderr.replace(path, "FILE")

    def test_bad_rows_name_file_line_key_and_value(self):
        head = "rows:\n  - name: a\n    kind: walk\n    base: walk_forward_ideal\n"
        fig = "    figure: {step_length: 0.15, time_scale: 1.3, steps: 8}\n"
        self.assertIn("FILE:2: kind: 'run': expected one of",
                      self.refused(head.replace("kind: walk", "kind: run") + fig))
        self.assertIn("FILE:2: colour: 'red': unknown key", self.refused(head + fig + "    colour: red\n"))
        self.assertIn("FILE:5: figure.steps: 0: a whole number",
                      self.refused(head + fig.replace("steps: 8", "steps: 0")))
        self.assertIn("FILE:5: figure.time_scale: None: missing",
                      self.refused(head + "    figure: {step_length: 0.15, steps: 8}\n"))
        self.assertIn("FILE:6: short.minutes: 1: a walk row's short check may set only steps",
                      self.refused(head + fig + "    short: {minutes: 1}\n"))
        self.assertIn("FILE:2: expect: 'maybe': expected ok or fails",
                      self.refused(head + fig + "    expect: maybe\n"))
        push = ("rows:\n  - name: p\n    kind: push\n    base: stand\n"
                "    figure:\n      impulse: {+z: 3}\n")
        self.assertIn("FILE:6: figure.impulse.+z: 3: expected +x, -x, +y or -y", self.refused(push))
        walk_push = ("rows:\n  - name: p\n    kind: push\n    base: stand\n"
                     "    figure: {impulse: {+x: 30, +y: 11}, start: 9.8}\n")
        self.assertIn("FILE:5: figure.start: -1: a number > 0 [s]",
                      self.refused(walk_push.replace("9.8", "-1")))
        self.assertIn("FILE:5: figure.start.+y: 0: a number > 0 [s]",
                      self.refused(walk_push.replace("9.8", "{+x: 9.8, +y: 0}")))
        self.assertIn("FILE:5: figure.start: {'+x': 9.8}: a start [s] for each of the impulse's "
                      "directions (+x, +y)", self.refused(walk_push.replace("9.8", "{+x: 9.8}")))
        self.assertIn("FILE:6: short.impulse.+y: 12: not the figure's (figure.impulse.+y: 11)",
                      self.refused(walk_push + "    short: {impulse: {+y: 12}}\n"))
        self.assertIn("FILE:6: short.impulse.-x: 30: not the figure's (figure.impulse.-x: absent)",
                      self.refused(walk_push + "    short: {impulse: {-x: 30}}\n"))

    def test_a_push_at_a_phase_of_a_walk(self):
        # figure.start sets the push's start; short runs some of its directions
        row = {"name": "p", "kind": "push", "base": "scenarios/push_limit/walk_drives.yaml",
               "figure": {"impulse": {"+x": 30, "-y": 15}, "start": 11.82},
               "short": {"impulse": {"-y": 15}}}
        long_checks = cap.row_checks(row, True)
        self.assertEqual([p["disturbances[0].impulse"] for _, p, _ in long_checks],
                         [[30, 0, 0], [0, -15, 0]])
        self.assertEqual({p["disturbances[0].start"] for _, p, _ in long_checks}, {11.82})
        (label, point, _), = cap.row_checks(row, False)
        self.assertEqual(label, "-y 15 N s at 11.82 s")
        self.assertEqual(point, {"disturbances[0].impulse": [0, -15, 0],
                                 "disturbances[0].start": 11.82})
        # a start for each direction
        row["figure"]["start"] = {"+x": 11.82, "-y": 12.16}
        self.assertEqual([p["disturbances[0].start"] for _, p, _ in cap.row_checks(row, True)],
                         [11.82, 12.16])
        # without a start the base's own stands
        del row["figure"]["start"]
        for _, p, _ in cap.row_checks(row, True):
            self.assertNotIn("disturbances[0].start", p)


class PlannedTurn(unittest.TestCase):
    def test_turn_in_places_plan(self):
        # turn_in_place: 18 steps of 15 deg reach 180.8 deg (docs/WALKING.md)
        self.assertAlmostEqual(cap.planned_turn(18, 15), 180.833, places=3)
        self.assertEqual(cap.planned_turn(4, 0), 0)


class RealRun(unittest.TestCase):
    def test_the_readers_take_a_real_run(self):
        # `stand` for 0.3 s on the drives: its log has the columns the
        # script reads, its summary the drives section; it walks nowhere
        with tempfile.TemporaryDirectory() as d:
            subprocess.run([KUBIR, "run", "stand", "--duration", "0.3", "--out", d], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            with open(os.path.join(d, "summary.json")) as f:
                s = json.load(f)
            log = cap.read_log(os.path.join(d, "log.csv"), ("_power",))
            self.assertEqual(len(log["time"]), s["samples"])
            self.assertIn("left_knee_power", log)
            self.assertTrue(math.isfinite(cap.yaw(log, 0)))
            self.assertEqual(cap.lift_offs(log), [])
            figures = cap.drive_figures(s)
            self.assertIsNotNone(figures)
            ok, info = cap.judge_walk(s, log, 1.0)
            self.assertFalse(ok)
            self.assertIn("walked", info["reason"])


    def test_design_page_of_a_made_up_walk_folder(self):
        # two motors x two leads, one design with no sustained walk; the
        # best design's run is a real 0.3 s `stand` on the drives
        with tempfile.TemporaryDirectory() as d:
            run = os.path.join(d, "round_00", "runs", "0000")
            subprocess.run([KUBIR, "run", "stand", "--duration", "0.3", "--out", run], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            head = ["drive_overrides.knee.motor", "drive_overrides.knee.screw_lead"]
            designs = [("M1", "0.002", "0.1000", "2"), ("M1", "0.004", "0.2000", "1.5"),
                       ("M2", "0.002", "", ""), ("M2", "0.004", "0.1500", "1.7")]
            limits = [[m, lead, "0.00", "0.2", sc, v, "1.0", "", "", "", "", ""]
                      for m, lead, v, sc in designs]
            cap.write_csv(os.path.join(d, "walk_limits.csv"), head + [
                "added_motor_mass_kg", "step_length_m", "sustained_scale", "cruise_speed_mps",
                "cost_of_transport", "most_at_voltage_share", "least_winding_margin_c",
                "next_faster_scale", "next_faster_reason", "verdict"], limits)
            # walk.csv: the design, then WALK_HEAD (step, scale, ss, ds, planned,
            # sustained, reason, cruise, ..., folder)
            walk = [[m, lead, "0.2", sc, "", "", "", "yes", "", v] + [""] * 8 +
                    [run if lead == "0.004" and m == "M1" else "elsewhere"]
                    for m, lead, v, sc in designs if v]
            cap.write_csv(os.path.join(d, "walk.csv"), head + cap.WALK_HEAD, walk)
            r = subprocess.run([sys.executable, os.path.join(cap.HERE, "capability.py"), "report", d,
                                "--kubir", KUBIR], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(d, "report.html")) as f:
                page = f.read()
            # one curve per motor, its sustained leads in order, in mm
            with open(os.path.join(d, "report", "fastest_walk_0.csv")) as f:
                self.assertEqual(f.read(), "lead_mm,cruise_speed_mps\n2,0.1000\n4,0.2000\n")
            with open(os.path.join(d, "report", "fastest_walk_1.csv")) as f:
                self.assertEqual(f.read(), "lead_mm,cruise_speed_mps\n4,0.1500\n")
            self.assertIn("no sustained walk in the range", page)
            # the heat at that pace from the run's log (walk_limits.csv has no
            # heat columns): a 0.3 s stand has no cruise; a missing run no log
            self.assertIn("<th>cruise_hottest_steady_c</th><th>cruise_first_at_max_min</th>", page)
            self.assertIn("<td>no cruise</td><td>no cruise</td></tr>", page)
            self.assertIn("<td>no log (elsewhere)</td>", page)
            self.assertIn("<tr style='font-weight:bold'><td>M1, screw_lead=0.004</td>", page)
            for png in ("fastest_walk.png", "best_knee_envelope.png"):
                self.assertTrue(os.path.exists(os.path.join(d, "report", png)), png)
            self.assertTrue(os.path.exists(os.path.join(run, "report", "drive_envelope_knee.png")))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: scripts_capability_test.py KUBIR")
    KUBIR = sys.argv.pop(1)
    unittest.main()
