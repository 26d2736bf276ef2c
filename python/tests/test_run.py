"""kubir.run, kubir.load_run, kubir.sweep, kubir.model_info against the
command line that drives the same C++ code."""

import hashlib
import json
import subprocess
import threading
import time

import numpy as np
import pytest

import kubir
from conftest import ROOT, faulty_scenario

SHORT = 0.3  # [s] simulated per run: the suite stays short
# share of the ticks a free GIL lets through that must come (the machine
# is shared: a tenth, far above what a held GIL allows)
TICK_SHARE = 0.1


def md5(path):
    return hashlib.md5(path.read_bytes()).hexdigest()


def test_log_is_byte_identical_to_kubir_run(tmp_path, kubir_exe):
    subprocess.run([kubir_exe, "run", "walk_fast_ideal", "--duration",
                    str(SHORT), "--out", str(tmp_path / "cli")], check=True,
                   cwd=ROOT, capture_output=True)
    r = kubir.run("walk_fast_ideal", out=str(tmp_path / "py"),
                  duration=SHORT)
    assert md5(tmp_path / "py" / "log.csv") == md5(tmp_path / "cli" /
                                                   "log.csv")
    assert r.folder == str(tmp_path / "py")
    cli = json.loads((tmp_path / "cli" / "summary.json").read_text())
    for key in ("steps", "samples", "distance_forward_m", "max_loop_gap_m"):
        assert r.summary[key] == cli[key]


def test_log_arrays_are_the_file_read_back(tmp_path):
    r = kubir.run("walk_fast_ideal", out=str(tmp_path), duration=SHORT)
    back = kubir.load_run(str(tmp_path))
    assert list(r.log) == list(back.log)
    for name, col in r.log.items():
        np.testing.assert_array_equal(col, back.log[name], err_msg=name)
    assert back.summary == r.summary
    assert r.log["phase"].dtype.kind == "U"  # strings, the walk's phases
    assert len(r.log["time"]) == r.summary["samples"]
    assert r.log["time"][1] - r.log["time"][0] == pytest.approx(0.005)


def test_run_without_folder_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = kubir.run("stand", duration=SHORT)
    assert r.folder is None and list(tmp_path.iterdir()) == []
    assert r.summary["status"] == "completed" and not r.summary["fell"]


def test_overrides_reach_the_run():
    r = kubir.run("stand", duration=SHORT,
                  overrides={"model_overrides.body_mass_scale": 1.2})
    info = kubir.model_info()
    assert r.summary["model_overrides"]["total_mass_kg"] == pytest.approx(
        1.2 * info["total_mass_kg"])


def test_support_polygons_hold_the_zmp_margin():
    r = kubir.run("stand", duration=SHORT, support_polygon=True)
    poly = r.support_polygon
    assert poly.shape == (r.summary["samples"], 16, 2)
    # standing on both feet: a polygon of at least 4 vertices every sample
    assert np.all(np.sum(~np.isnan(poly[:, :, 0]), axis=1) >= 4)
    assert kubir.run("stand", duration=SHORT).support_polygon is None


def test_gil_is_released_while_it_runs():
    ticks = [0]
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    try:
        start = ticks[0]
        r = kubir.run("stand", duration=1.0)
        during = ticks[0] - start
    finally:
        done.set()
        t.join()
    # the thread ticks about once per ms when the GIL is free; a held GIL
    # would let it tick a few times at most (Python's switch interval is
    # 5 ms: only when the run starts and ends)
    assert during > max(10, TICK_SHARE * r.summary["wall_time_s"] / 0.001)


def test_bad_input_raises():
    with pytest.raises(kubir.ScenarioError, match="no_such_scenario"):
        kubir.run("no_such_scenario")
    with pytest.raises(TypeError, match="scenario must be a str"):
        kubir.run(3)
    with pytest.raises(TypeError, match="duration must be a number"):
        kubir.run("stand", duration="long")


def test_bad_values_name_the_key():
    with pytest.raises(kubir.ScenarioError, match="duration -1"):
        kubir.run("stand", duration=-1)
    with pytest.raises(kubir.ScenarioError, match="controller.params.nope"):
        kubir.run("stand", overrides={"controller.params.nope": 1})
    with pytest.raises(kubir.ScenarioError, match=":1: 'duration'"):
        kubir.run("stand", overrides={"duration": "long"})
    with pytest.raises(TypeError, match="overrides"):
        kubir.run("stand", overrides={"duration": float("nan")})
    with pytest.raises(TypeError, match="overrides must be a dict"):
        kubir.run("stand", overrides=[("duration", 1)])
    assert issubclass(kubir.ScenarioError, kubir.Error)
    assert issubclass(kubir.RunFailed, kubir.Error)


def test_a_failing_run_raises_run_failed(tmp_path, test_plugins):
    sc = faulty_scenario(tmp_path, "fault: runtime_error, at: 0.05")
    with pytest.raises(kubir.RunFailed, match="faulty: boom") as e:
        kubir.run(sc, out=str(tmp_path / "out"))
    assert "failed run in" in str(e.value)
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["status"] == "failed"
    with pytest.raises(kubir.Error, match="'failed'"):
        kubir.load_run(str(tmp_path / "out"))


def test_load_run_of_a_missing_folder(tmp_path):
    with pytest.raises(kubir.Error, match="summary.json"):
        kubir.load_run(str(tmp_path / "none"))


def test_mujoco_errors_raise_and_the_interpreter_lives():
    with pytest.raises(kubir.Error, match="MuJoCo error: test message"):
        kubir._kubir._mujoco_error("test message")
    assert kubir.run("stand", duration=0.05).summary["status"] == "completed"


def test_model_info_is_kubir_model_info(kubir_exe):
    cli = json.loads(subprocess.run([kubir_exe, "model", "info", "--json"],
                                    check=True, capture_output=True,
                                    cwd=ROOT).stdout)
    assert kubir.model_info() == cli
    with pytest.raises(kubir.ScenarioError, match="no_such_pose"):
        kubir.model_info(pose="no_such_pose")


def test_sweep_table(tmp_path):
    f = tmp_path / "masses.yaml"
    f.write_text("base: stand\nset:\n  duration: 0.1\naxes:\n"
                 "  - path: model_overrides.body_mass_scale\n"
                 "    values: [0.9, 1.1]\n")
    t = kubir.sweep(str(f), str(tmp_path / "out"), jobs=2)
    np.testing.assert_array_equal(t["model_overrides.body_mass_scale"],
                                  [0.9, 1.1])
    assert list(t["status"]) == ["completed", "completed"]
    assert (tmp_path / "out" / "sweep.csv").exists()
    with pytest.raises(kubir.ScenarioError, match="axes"):
        f.write_text("base: stand\n")
        kubir.sweep(str(f), str(tmp_path / "bad"))
