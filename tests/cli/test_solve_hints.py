"""What `magloc solve` says when most frames have no pose (issue 21, defect 4).

The README's `simulate ... --earth default --offset 2`, then `solve`, gave "500 of 500 frames without
a pose (500 implausible chi²/dof)" and blamed "the number of magnets in the layout". The cause was the
background left in the samples; the message must name it and what to give.
"""

from __future__ import annotations

import pytest

from magloc.cli import main
from magloc.device.flash import DEFAULT_LAYOUT
from magloc.tables import read_poses

L = str(DEFAULT_LAYOUT)


def _simulate(path, *extra):
    argv = ["simulate", "--layout", L, "--path", "circle:0,0,40:30", "--axis", "tangent", "--steps", "40"]
    assert main([*argv, "--filter", "4", *extra, "--out", str(path)]) == 0


@pytest.mark.parametrize("mode", ["batch", "track"])
def test_a_uniform_background_is_named(tmp_path, capsys, mode):
    _simulate(tmp_path / "s.csv", "--earth", "default", "--offset", "2")
    capsys.readouterr()
    argv = ["solve", "--layout", L, "--samples", str(tmp_path / "s.csv"), "--mode", mode]
    assert main([*argv, "--out", str(tmp_path / "p.csv")]) == 0
    err = capsys.readouterr().err
    assert "40 of 40 frames without a pose (40 implausible chi²/dof" in err
    assert "uniform field" in err and "--fit-background" in err and "--background BG.toml" in err
    assert "number of magnets" not in err
    # ...and what it suggests works: every frame a pose
    assert main([*argv, "--fit-background", "--out", str(tmp_path / "p2.csv")]) == 0
    assert read_poses(tmp_path / "p2.csv")["converged"].all()


def test_per_sensor_offsets_are_named(tmp_path, capsys):
    _simulate(tmp_path / "s.csv", "--offset", "5")
    capsys.readouterr()
    assert main(["solve", "--layout", L, "--samples", str(tmp_path / "s.csv"), "--out", str(tmp_path / "p.csv")]) == 0
    err = capsys.readouterr().err
    assert "chi²/dof > 3" in err
    assert "offset per sensor" in err and "--background BG.toml" in err and "--calibration CAL.toml" in err


def test_clean_samples_say_nothing_more(tmp_path, capsys):
    _simulate(tmp_path / "s.csv")
    capsys.readouterr()
    assert main(["solve", "--layout", L, "--samples", str(tmp_path / "s.csv"), "--out", str(tmp_path / "p.csv")]) == 0
    assert "offset" not in capsys.readouterr().err
