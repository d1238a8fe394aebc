"""A finished fit is a pose only with a magnet in sight and a plausible chi2."""

from pathlib import Path

import numpy as np
import pytest

import magloc
from helpers.loc import NOISE, random_axes, random_box, simulate
from magloc.cli import main
from magloc.errors import InputError
from magloc.layout import dump_layout, load_layout
from magloc.localize.fit import acceptance as A
from magloc.localize.fit.solver import TERMINATION_MESSAGES
from magloc.localize.solving import solve
from magloc.localize.tracking.tracker import Tracker
from magloc.tables import read_poses, write_samples


def test_noise_alone_is_no_magnet_not_a_pose(grid_layout):
    rng = np.random.default_rng(1)
    field = rng.normal(size=(40, 20, 3)) * NOISE
    for mode in ("batch", "track"):
        sol = solve(grid_layout, field, mode=mode)
        assert not sol.converged.any()
        assert set(sol.status.tolist()) == {A.NO_MAGNET}, mode
    assert "No magnet" in TERMINATION_MESSAGES[A.NO_MAGNET]


def test_a_magnet_in_sight_is_still_accepted(grid_layout):
    rng = np.random.default_rng(2)
    F = 50
    pos = random_box(rng, F, 0.04, 0.05, (0.015, 0.06))
    sol = solve(grid_layout, simulate(grid_layout, pos, random_axes(rng, F), rng))
    assert sol.converged.all()
    assert np.abs(sol.position - pos).max() < 3e-3


def test_pose_outside_the_visible_volume_and_implausible_chi2(grid_layout):
    import dataclasses

    rng = np.random.default_rng(3)
    pos = np.array([[0.0, 0.01, 0.03]] * 3)
    field = simulate(grid_layout, pos, random_axes(rng, 3), rng)
    sol = solve(grid_layout, field)
    assert sol.converged.all()
    far = sol.position.copy()
    far[0] = [0, 0, 10 * A.visible_distance(grid_layout)]
    moved = dataclasses.replace(sol, position=far)
    assert A.classify(moved, grid_layout, field).tolist() == [A.OUTSIDE, int(sol.status[1]), int(sol.status[2])]
    # Residuals 8x the stated noise (chi2/dof ~ 64): not a plausible fit of this layout's data.
    noisy = simulate(grid_layout, pos, random_axes(rng, 3), rng, noise=8 * NOISE)
    assert (solve(grid_layout, noisy).status == A.BAD_FIT).all()


def test_tracker_reports_no_magnet_when_it_is_taken_away(grid_layout):
    rng = np.random.default_rng(4)
    tr = Tracker(grid_layout)
    axis = random_axes(rng, 1)
    got = [tr.update(simulate(grid_layout, np.array([[0.0, 0.0, 0.03]]), axis, rng)[0]).status for _ in range(3)]
    got += [tr.update(rng.normal(size=(20, 3)) * NOISE).status for _ in range(3)]
    assert all(s > 0 for s in got[:3]) and got[3:] == [A.NO_MAGNET] * 3


def _layout_file(tmp_path, grid_layout, positions):
    path = tmp_path / "l.toml"
    dump_layout(grid_layout.replace(positions=positions), path)
    return path


def test_degenerate_layouts_refused_by_the_fits_loader(tmp_path, grid_layout):
    """The file is valid (load_layout reads it); the fit refuses it (load_solvable_layout, every command)."""
    from magloc.localize.fit.crlb import load_solvable_layout

    one_point = _layout_file(tmp_path, grid_layout, np.zeros((20, 3)))
    assert load_layout(one_point).n_sensors == 20
    with pytest.raises(InputError, match="all at one point"):
        load_solvable_layout(one_point)
    # the command refuses the layout rather than reporting poses from it
    assert main(["solve", "--layout", str(one_point), "--samples", "nothing.csv"]) == 1


def test_sample_values_of_1e30_are_an_error_with_the_line(tmp_path, grid_layout, capsys):
    lay = _layout_file(tmp_path, grid_layout, grid_layout.positions)
    s = tmp_path / "s.csv"
    write_samples(s, np.arange(3) * 0.01, np.full((3, 20, 3), 1e30 * 1e-6), grid_layout.ids)
    assert main(["solve", "--layout", str(lay), "--samples", str(s)]) == 1
    err = capsys.readouterr().err
    assert "line 3" in err and "out of range" in err and "Traceback" not in err


@pytest.mark.parametrize("value", ["1e300", "-1e300"])
def test_layout_position_of_1e300_is_an_error(tmp_path, grid_layout, value, capsys):
    lay = _layout_file(tmp_path, grid_layout, grid_layout.positions)
    text = lay.read_text().replace("position = [-45.0, -60.0, 0.0]", f"position = [{value}, -60.0, 0.0]", 1)
    assert value in text
    lay.write_text(text)
    assert main(["crlb", "--layout", str(lay), "--at", "0,0,40"]) == 1
    err = capsys.readouterr().err
    assert "sensor id 0 position" in err and "magnitude" in err


def test_solve_csv_status_column_says_no_magnet(tmp_path, grid_layout):
    lay = _layout_file(tmp_path, grid_layout, grid_layout.positions)
    s, out = tmp_path / "s.csv", tmp_path / "p.csv"
    rng = np.random.default_rng(5)
    write_samples(s, np.arange(10) * 0.01, rng.normal(size=(10, 20, 3)) * NOISE, grid_layout.ids)
    assert main(["solve", "--layout", str(lay), "--samples", str(s), "--out", str(out)]) == 0
    p = read_poses(out)
    assert (p["converged"] == 0).all() and (p["status"] == A.NO_MAGNET).all() and np.isnan(p["x"]).all()


def _demo_board(path, seed):
    """The built-in board as the demo runs it (datasheet noise at OSR 0 / DIG_FILT 2, the firmware's
    moving average of 4) along ``path``: the fields the tracker sees (F, S, 3) T."""
    from magloc.layout import load_layout
    from magloc.sim.simulate import simulate as simulate_board

    lay = load_layout(Path(magloc.__file__).parent / "data" / "grid4x5.toml")
    return lay, simulate_board(lay, path, window=lay.array["filter"], seed=seed).field_ut * 1e-6


@pytest.mark.slow
def test_the_demos_magnet_is_a_pose_and_an_empty_board_gives_none():
    """The demo's magnet (40 mm above the board, the datasheet noise) stands at the edge of what the array
    sees: ≥ 98 % of its frames are poses. A board without a magnet for 60 s at the full 140 Hz (8,400
    frames) gives none."""
    from magloc.sim import paths

    full = lay_filter = 4  # the first W − 1 cycles are FILLING: the live pipeline leaves them out of the fit
    lay, field = _demo_board(paths.circle([0.0, 0.0, 0.040], 0.030, 2000, rate_hz=140.0), seed=4)
    assert lay.array["filter"] == lay_filter
    sol = Tracker(lay).run(field[full - 1 :])
    assert (sol.status > 0).mean() >= 0.98
    _, empty = _demo_board(paths.static([0.0, 0.0, 1e3], n=8400, rate_hz=140.0), seed=5)
    sol = solve(lay, empty[full - 1 :])  # every frame a cold start, as the tracker's are without a pose
    assert not (sol.status > 0).any()
    assert set(np.unique(sol.status).tolist()) <= {A.NO_MAGNET, A.OUTSIDE}
