"""Command-line values that are refused: --seconds -1/nan, --cycles 0; and the
background warning when the field moves while it is recorded."""

import numpy as np
import pytest

from helpers.loc import random_axes, simulate
from magloc.cli import main
from magloc.layout import dump_layout
from magloc.tables import write_samples


@pytest.mark.parametrize(
    "argv",
    [
        ["run", "--port", "P", "--seconds", "-1"],
        ["run", "--port", "P", "--seconds", "nan"],
        ["run", "--port", "P", "--seconds", "inf"],
        ["run", "--port", "P", "--cycles", "0"],
        ["record", "--port", "P", "--out", "x.mlrec", "--seconds", "0"],
    ],
)
def test_bad_durations_are_refused(argv, capsys):
    with pytest.raises(SystemExit) as e:
        main(argv)
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert "must be a positive number of seconds" in err or "must be a whole number" in err


@pytest.mark.parametrize("moving", [False, True])
def test_background_refuses_a_magnet_that_moves(tmp_path, grid_layout, capsys, moving):
    rng = np.random.default_rng(9)
    F = 200
    lay = tmp_path / "l.toml"
    dump_layout(grid_layout, lay)
    if moving:  # a magnet passing 5 cm above the array while the background is recorded
        x = np.linspace(-0.1, 0.1, F)
        pos = np.column_stack([x, np.zeros(F), np.full(F, 0.05)])
        field = simulate(grid_layout, pos, random_axes(rng, 1).repeat(F, 0), rng)
    else:
        field = rng.normal(size=(F, 20, 3)) * grid_layout.noise[0]
    write_samples(tmp_path / "s.csv", np.arange(F) * 0.01, field + 30e-6, grid_layout.ids)
    args = ["calibrate", "background", "--layout", str(lay), "--samples", str(tmp_path / "s.csv")]
    # a magnet that moved through the recording is found in its frames: refused, no file (issue 21)
    assert main([*args, "--out", str(tmp_path / "bg.toml")]) == (1 if moving else 0)
    err = capsys.readouterr().err
    assert ("a magnet is in this background recording" in err) == moving
    assert (tmp_path / "bg.toml").exists() != moving
