"""`calibrate background` with the magnet present (issue 21, defect 3): refused or named.

It averaged a circling magnet into the background without a word (mean |B| 4.47 µT); every later
frame would have had that mean subtracted.
"""

from __future__ import annotations

from pathlib import Path

from magloc.cli import main
from magloc.device.flash import DEFAULT_LAYOUT

DATA = Path(__file__).resolve().parents[1] / "data"
L = str(DEFAULT_LAYOUT)


def background(*argv):
    return main(["calibrate", "background", *map(str, argv)])


def test_a_moving_magnet_is_refused(tmp_path, capsys):
    """The virtual board's capture: the magnet circles 40 mm above the grid."""
    out = tmp_path / "bg.toml"
    assert background("--layout", DATA / "grid4x5.toml", "--recording", DATA / "circle_4x5.bin", "--out", out) == 1
    err = capsys.readouterr().err
    assert "a magnet is in this background recording" in err and "moving by up to" in err
    assert "take it far from the array" in err and not out.exists()


def _simulated(tmp_path, path):
    argv = ["simulate", "--layout", L, "--path", path, "--steps", "100", "--filter", "4"]
    assert main([*argv, "--earth", "default", "--offset", "2", "--out", str(tmp_path / "s.csv")]) == 0
    return tmp_path / "s.csv"


def test_no_magnet_says_nothing_more(tmp_path, capsys):
    samples = _simulated(tmp_path, "static:0,0,2000")  # 2 m away: no field above the noise
    capsys.readouterr()
    assert background("--layout", L, "--samples", samples, "--out", tmp_path / "bg.toml") == 0
    err = capsys.readouterr().err
    assert "warning" not in err and "a magnet" not in err and (tmp_path / "bg.toml").exists()


def test_a_still_magnet_is_named(tmp_path, capsys):
    samples = _simulated(tmp_path, "static:10,0,40")
    capsys.readouterr()
    assert background("--layout", L, "--samples", samples, "--out", tmp_path / "bg.toml") == 0
    err = capsys.readouterr().err
    assert "warning:" in err and "localize a magnet at (" in err and "record the background again" in err
    # fixed iron looks like a parked magnet: the file is written, the user decides
    assert "magloc-background" in (tmp_path / "bg.toml").read_text()
