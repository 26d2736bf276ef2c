"""KUBIR-Sim from Python: run, read, step and control the KUBIR biped.

    import kubir
    run = kubir.run("walk_fast", duration=3)
    print(run.summary["distance_forward_m"], run.log["zmp_x"].max())

The runner, the log reader and the sweeps are the C++ ones (the `_kubir`
extension); docs/PYTHON.md describes the API, the environment and the
measured speeds.
"""

import json
import os
import threading
import urllib.parse

import numpy as np

from . import _kubir
from ._kubir import Error, RunFailed, ScenarioError
from .env import Box, KubirEnv

__all__ = [
    "Box", "Error", "KubirEnv", "Run", "RunFailed", "ScenarioError", "Sim",
    "load_run", "model_info", "run", "scenarios", "sweep",
]


def _columns(names, table, phases):
    """{column: 1-D float64 array} from a (rows, cols) table; `phase` as
    strings when the log has it."""
    log = {name: np.ascontiguousarray(table[:, i])
           for i, name in enumerate(names)}
    if phases is not None:
        log["phase"] = np.array(phases, dtype=str)
    return log


class Run:
    """A finished run: `summary` (summary.json as a dict), `log` (numpy
    arrays by log column, `phase` as strings), `folder` (where log.csv and
    summary.json are, None for a run without files)."""

    def __init__(self, summary, log, folder):
        self.summary = summary
        self.log = log
        self.folder = folder
        self.support_polygon = None  # kubir.run(..., support_polygon=True)

    @property
    def columns(self):
        return list(self.log)

    def __repr__(self):
        s = self.summary
        return (f"<kubir.Run {s.get('scenario')!r}: {s.get('samples')} samples,"
                f" fell={s.get('fell')}, folder={self.folder!r}>")


def _check_str(value, what):
    if not isinstance(value, (str, os.PathLike)):
        raise TypeError(f"{what} must be a str or path, got "
                        f"{type(value).__name__} {value!r}")
    return os.fspath(value)


def _overrides_yaml(overrides, what):
    """A dict of dotted path: value as the YAML text the C++ side applies
    (JSON is YAML: the values keep their types); "" for None."""
    if overrides is None:
        return ""
    if not isinstance(overrides, dict):
        raise TypeError(f"{what}: overrides must be a dict of dotted "
                        f"path: value, got {type(overrides).__name__}")
    for key in overrides:
        if not isinstance(key, str):
            raise TypeError(f"{what}: overrides key {key!r} is not a str "
                            "(a dotted path)")
    try:
        return json.dumps(overrides, allow_nan=False)
    except (TypeError, ValueError) as e:
        raise TypeError(f"{what}: overrides: {e}") from None


class Sim(_kubir.Sim):
    """A scenario stepped from Python: Sim(scenario, controller=None,
    overrides=None). `controller`: None (the scenario's plugin), a callable
    f(sim) run at every physics step in its place (it writes sim.ctrl), or
    "targets" (a PD toward sim.targets, joint angles per actuator, with the
    stand controller's gains). reset(seed=None), step(n=1), time, and
    qpos, qvel, ctrl, sensordata as numpy views of mjData (writing one
    changes the simulation; views stay valid across reset()). A step is the
    runner's (the scenario's pushes included); a step that diverges raises
    RunFailed and the Sim needs reset()."""

    def __init__(self, scenario, controller=None, overrides=None):
        super().__init__(_check_str(scenario, "kubir.Sim: scenario"),
                         controller, _overrides_yaml(overrides, "kubir.Sim"))


def run(scenario, out=None, duration=None, overrides=None,
        support_polygon=False):
    """Runs `scenario` (a name in scenarios/ or a file) as `kubir run` does;
    with `out`, writes log.csv and summary.json there (the same bytes as
    `kubir run SCENARIO --out OUT`). `duration` [s] replaces the scenario's;
    `overrides` is a dict of dotted paths into the scenario (a sweep file's
    `set`: {"controller.params.gait.step_length": 0.2}).
    `support_polygon`: also keep each sample's support polygon (the hull of
    the soles in contact, the one zmp_margin is measured in) as
    Run.support_polygon, an array (samples, 16, 2), NaN past its vertices.

    Raises ScenarioError on bad input (nothing runs), RunFailed when the run
    fails (divergence, a controller's error; the failed run's files are in
    `out` or `out`.failed), KeyboardInterrupt on Ctrl-C. The GIL is released
    while it runs."""
    scenario = _check_str(scenario, "kubir.run: scenario")
    if out is not None:
        out = _check_str(out, "kubir.run: out")
    if duration is not None:
        if isinstance(duration, bool) or not isinstance(
                duration, (int, float, np.integer, np.floating)):
            raise TypeError("kubir.run: duration must be a number of seconds,"
                            f" got {type(duration).__name__} {duration!r}")
        duration = float(duration)
    overrides_yaml = _overrides_yaml(overrides, "kubir.run")
    main = threading.current_thread() is threading.main_thread()
    names, table, phases, summary, polygons = _kubir.run(
        scenario, out, duration, overrides_yaml, main, bool(support_polygon))
    r = Run(json.loads(summary), _columns(names, table, phases), out)
    r.support_polygon = None if polygons is None else polygons.reshape(
        len(polygons), -1, 2)
    return r


def load_run(folder):
    """A run folder read back (log.csv and summary.json) as a Run; a folder
    without a complete run raises Error naming it and its status."""
    folder = _check_str(folder, "kubir.load_run: folder")
    summary_path = os.path.join(folder, "summary.json")
    try:
        with open(summary_path, encoding="utf-8") as f:
            summary = json.load(f)
    except OSError as e:
        raise Error(f"kubir.load_run: '{summary_path}': {e.strerror}") from None
    except ValueError as e:
        raise Error(f"kubir.load_run: '{summary_path}': not JSON ({e})") \
            from None
    if summary.get("status") != "completed":
        raise Error(f"kubir.load_run: '{folder}' holds a run that is "
                    f"{summary.get('status')!r}: {summary.get('error')}")
    names, table, phases = _kubir.read_log(os.path.join(folder, "log.csv"))
    if phases is not None:  # log.csv percent-encodes ',', '"', '%'
        phases = [urllib.parse.unquote(p) for p in phases]
    return Run(summary, _columns(names, table, phases), folder)


def _as_array(values):
    """A sweep column: float64 when every cell is a number ("" is NaN),
    else strings."""
    try:
        return np.array([float(v) if v != "" else np.nan for v in values])
    except ValueError:
        return np.array(values, dtype=str)


def sweep(file, out, jobs=1):
    """Runs a sweep file's points (`kubir sweep FILE --out OUT --jobs N`,
    resumable) and returns its table (sweep.csv) as {column: array}: index,
    one column per axis, status, error and the summaries' figures."""
    file = _check_str(file, "kubir.sweep: file")
    out = os.path.abspath(_check_str(out, "kubir.sweep: out"))
    if isinstance(jobs, bool) or not isinstance(jobs, (int, np.integer)):
        raise TypeError(f"kubir.sweep: jobs must be an int, got {jobs!r}")
    rows = _kubir.sweep(file, out, int(jobs))
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    table = {}
    for k in keys:
        cells = [r.get(k, "") for r in rows]
        table[k] = (np.array(cells, dtype=str) if k in ("status", "error")
                    else _as_array([str(c) for c in cells]))
    return table


def model_info(model=None, pose="stand"):
    """`kubir model info --json` as a dict (default model/scene.xml,
    evaluated in keyframe `pose`, "qpos0" for the reference pose)."""
    model = "" if model is None else _check_str(model, "kubir.model_info")
    return json.loads(_kubir.model_info(model, _check_str(pose, "pose")))


def scenarios():
    """The shipped scenario names (`kubir list`)."""
    return list(_kubir.scenarios())
