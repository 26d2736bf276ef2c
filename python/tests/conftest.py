"""Shared set-up of the kubir pytest suite (run by ctest: python/CMakeLists.txt
sets KUBIR_BUILD_DIR and PYTHONPATH)."""

import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))
BUILD = os.environ.get("KUBIR_BUILD_DIR", os.path.join(ROOT, "build"))
sys.path.insert(0, os.path.join(BUILD, "python"))
sys.path.insert(0, os.path.join(ROOT, "examples"))
# the sanitized build preloads the ASan runtime into this interpreter
# (python/CMakeLists.txt); the `kubir` processes the tests and kubir.sweep
# start carry their own: not preloaded again
os.environ.pop("LD_PRELOAD", None)


@pytest.fixture
def kubir_exe():
    return os.path.join(BUILD, "kubir")


@pytest.fixture
def test_plugins(monkeypatch):
    """The runner tests' plugins (faulty, test_hold) on KUBIR_PLUGIN_PATH."""
    d = os.path.join(BUILD, "test_plugins")
    if not os.path.isdir(d):
        pytest.skip(f"{d} not built (KUBIR_BUILD_TESTS)")
    monkeypatch.setenv("KUBIR_PLUGIN_PATH", d)
    return d


def faulty_scenario(tmp_path, params):
    """A pendulum scenario with the faulty test plugin (tests/plugins/)."""
    text = (f"name: faulty\nmodel: {ROOT}/tests/plugins/pendulum.xml\n"
            "duration: 0.2\ninitial: {keyframe: tilted}\n"
            f"controller:\n  name: faulty\n  params: {{{params}}}\n"
            "outputs: {log_period: 0.01}\n")
    path = tmp_path / "faulty.yaml"
    path.write_text(text)
    return str(path)
