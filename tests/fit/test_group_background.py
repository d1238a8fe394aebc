"""A background per sensor group in the pose fit: two kinds of sensor drifting apart."""

import numpy as np
import pytest

from helpers.loc import random_axes
from magloc.cli import main
from magloc.layout import Layout, dump_layout
from magloc.localize.fit.crlb import crlb
from magloc.localize.fit.solver import TERMINATION_MESSAGES
from magloc.localize.fit.unknowns import Unknowns, predict
from magloc.localize.solving import solve
from magloc.localize.tracking.tracker import Tracker
from magloc.tables import read_poses, write_samples

DRIFT = 1.0e-6  # T RMS per group and frame: the groups' drifts differ by about this much


def two_kinds():
    """The 4×5 grid, left half one kind (0.05 µT), right half another (0.25 µT)."""
    base = Layout.grid(4, 5, 0.030, moment=0.01, noise=0.1e-6)
    left = base.positions[:, 0] < base.positions[:, 0].mean()
    groups = tuple("mmc" if k else "lis" for k in left)
    noise = np.where(left, 0.05e-6, 0.25e-6)
    return base.replace(groups=groups, noise=noise)


def recording(layout, rng, F=80):
    pos = np.column_stack([rng.uniform(-0.03, 0.03, (F, 2)), rng.uniform(0.03, 0.06, F)])
    axis = random_axes(rng, F)
    drift = rng.normal(size=(F, len(layout.group_names), 3)) * DRIFT
    B = predict(layout.positions, layout.rotations, pos, axis, layout.moment)
    B = B + drift[:, layout.group_index] + rng.normal(size=B.shape) * layout.noise[None]
    return pos, axis, drift, B


def rms(a):
    return float(np.sqrt(np.mean(np.square(a))))


def test_per_group_background_reaches_the_bound_where_one_uniform_background_does_not():
    layout = two_kinds()
    pos, axis, drift, B = recording(layout, np.random.default_rng(21))
    per = solve(layout, B, fit_background=True, group_background=True)
    one = solve(layout, B, fit_background=True, acceptance=False)
    assert per.names[5:] == ("bx.0", "by.0", "bz.0", "bx.1", "by.1", "bz.1")
    assert one.names[5:] == ("bx", "by", "bz") and one.background.shape == (80, 3)
    assert per.converged.all() and per.background.shape == (80, 6)
    bound = crlb(layout, pos, axis, fit_background=True, group_background=True).position_rms
    err = np.linalg.norm(per.position - pos, axis=1)
    assert rms(err) / rms(bound) < 1.2
    # the covariance is honest: the error is what its σ says, and chi²/dof is the noise's
    assert 0.8 < rms(err) / rms(per.sigma_position) < 1.25
    assert 0.85 < np.median(per.reduced_chi2) < 1.15
    # the drift itself, per group, within its stated uncertainty
    sd = np.sqrt(np.einsum("fii->fi", per.covariance[:, 5:, 5:]))
    z = (per.background - drift.reshape(80, 6)) / sd
    assert rms(z) < 1.3
    # one background for both kinds: the drift that differs between them lands in the pose
    bound_one = crlb(layout, pos, axis, fit_background=True).position_rms
    assert rms(np.linalg.norm(one.position - pos, axis=1)) / rms(bound_one) > 3
    assert np.median(one.reduced_chi2) > 5


def test_tracker_and_cold_start_fit_per_group_and_match_batch():
    layout = two_kinds()
    pos, axis, _, B = recording(layout, np.random.default_rng(22), F=20)
    batch = solve(layout, B, fit_background=True, group_background=True)
    tracked = Tracker(layout, fit_background=True, group_background=True).run(B)
    assert tracked.converged.all()
    np.testing.assert_allclose(tracked.position, batch.position, atol=3 * batch.sigma_position.max())
    # a layout without groups keeps the uniform background whatever group_background says
    plain = layout.replace(groups=None)
    assert Unknowns.for_layout(plain, fit_background=True).names[5:] == ("bx", "by", "bz")


def test_unknowns_beyond_the_valid_data_are_refused_per_frame():
    layout = two_kinds()
    _, _, _, B = recording(layout, np.random.default_rng(23), F=2)
    valid = np.zeros((2, layout.n_sensors), bool)
    valid[0] = True
    valid[1, [0, 1, 18]] = True  # 9 components: enough for a uniform background (8), not per group (11)
    per = solve(layout, B, valid=valid, fit_background=True, group_background=True)
    assert per.status[1] == -2 and per.message(1) == TERMINATION_MESSAGES[-2] and per.converged[0]
    one = solve(layout, B, valid=valid, fit_background=True, acceptance=False)
    assert one.status[1] != -2


def test_mismatched_cold_start_is_refused():
    from magloc.errors import InputError
    from magloc.localize.fit.coldstart import ColdStart

    layout = two_kinds()
    with pytest.raises(InputError, match="group_background"):
        solve(
            layout,
            np.zeros((1, layout.n_sensors, 3)),
            fit_background=True,
            group_background=True,
            cold_start=ColdStart(layout, fit_background=True),
        )


def test_solve_cli_fits_per_group_when_the_layout_names_groups(tmp_path, capsys):
    layout = two_kinds()
    pos, axis, _, B = recording(layout, np.random.default_rng(24), F=30)
    dump_layout(layout, tmp_path / "l.toml")
    write_samples(tmp_path / "s.csv", np.arange(30) * 0.1, B, layout.ids)
    args = ["solve", "--layout", str(tmp_path / "l.toml"), "--samples", str(tmp_path / "s.csv"), "--fit-background"]
    assert main(args + ["--out", str(tmp_path / "p.csv")]) == 0
    p = read_poses(tmp_path / "p.csv")
    est = np.column_stack([p["x"], p["y"], p["z"]]) * 1e-3
    err = np.linalg.norm(est - pos, axis=1)
    bound = crlb(layout, pos, axis, fit_background=True, group_background=True).position_rms
    assert rms(err) / rms(bound) < 1.3
    assert "chi²/dof" not in capsys.readouterr().err  # the groups' drifts are explained
