"""Each example in examples/ runs (short) and does what it says."""

import numpy as np

import mass_study
import stand_pd_push
import walk_fast_zmp


def test_walk_fast_zmp_plot(tmp_path):
    png = tmp_path / "zmp.png"
    out = walk_fast_zmp.main([str(png), "--duration", "2.0"])
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert png.stat().st_size > 20000  # three panels drawn, not blank
    # our point-in-polygon test agrees with the runner's signed margin
    assert out["agree"] == 1.0
    assert 0 < out["rated"] < 10  # a knee motor's rating [N m]


def test_stand_pd_push_recovers(tmp_path):
    log = tmp_path / "push.csv"
    out = stand_pd_push.main([str(log), "--duration", "2.0"])
    assert not out["fell"]
    rows = np.loadtxt(log, delimiter=",", skiprows=1)
    assert rows.shape == (400, 4)  # 2 s at 5 ms
    assert out["peak"] > 0.002  # the push moved the pelvis by > 2 mm


def test_mass_study_demand_grows_with_mass(tmp_path):
    table = tmp_path / "masses.csv"
    out = mass_study.main([str(table), "--duration", "0.3",
                           "--scales", "0.8,1.0,1.2"])
    knee = [r[3] for r in out["rows"]]
    assert knee[0] < knee[1] < knee[2]
    assert len(table.read_text().splitlines()) == 4
