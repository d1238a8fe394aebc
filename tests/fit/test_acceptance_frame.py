"""The tracker's fast acceptance test (from the fit's own numbers) judges a frame as the general one does."""

import dataclasses

import numpy as np
import pytest

from helpers.loc import random_axes, simulate
from magloc.layout import Layout, MagnetSpec
from magloc.localize.fit import acceptance as A
from magloc.localize.fit.solver import single_frame
from magloc.localize.tracking.tracker import Tracker


def _frames(layout, rng):
    """(name, field (S, 3) T, valid (S,), start position, start axis) of each kind of frame."""
    out = []
    for k in range(12):
        p = np.array([rng.uniform(-0.04, 0.04), rng.uniform(-0.05, 0.05), rng.uniform(0.015, 0.07)])
        u = random_axes(rng, 1)[0]
        f = simulate(layout, p[None], u[None], rng)[0]
        valid = np.ones(layout.n_sensors, bool)
        if k % 3 == 1:
            valid[rng.integers(0, layout.n_sensors, 3)] = False
        if k % 4 == 2:
            f[rng.integers(0, layout.n_sensors), 1] = np.nan  # a component that never enters the fit
        out.append(("magnet", f, valid, p + rng.normal(0, 2e-3, 3), u))
        # the same pose with 8x the layout's noise: an implausible chi2
        noisy = simulate(layout, p[None], u[None], rng, noise=0.0)[0] + 8 * layout.noise * rng.normal(size=f.shape)
        out.append(("noisy", noisy, valid, p, u))
    for _ in range(6):  # noise alone, the fit started where a magnet was
        noise = layout.noise * rng.normal(size=(layout.n_sensors, 3))
        out.append(("noise", noise, None, np.array([0, 0, 0.05]), np.eye(3)[2]))
    return out


@pytest.mark.parametrize("model", ["dipole", "cylinder"])
def test_frame_assessment_equals_the_general_one(model):
    rng = np.random.default_rng(7)
    layout = Layout.grid(4, 5, 0.03)
    if model == "cylinder":
        spec = MagnetSpec(layout.moment, model="cylinder", dimensions=(0.004, 0.004), name="0")
        layout = layout.replace(magnets=(spec,))
    reach = A.visible_distance(layout)
    pool = (np.array([1e-4, 4e-3, 2e-5]), np.array([1e5, 3e6, 2e4]))
    kinds = set()
    for name, f, valid, p, u in _frames(layout, rng):
        vf = None if valid is None else valid[None]
        sol, parts = single_frame(layout, f[None], p[None], u[None], valid=vf)
        cases = [(sol, None), (sol, pool)]
        if sol.status[0] > 0:  # the same fit reported far outside what the array sees
            far = dataclasses.replace(sol, position=np.array([[0.0, 0.0, 3 * reach]]))
            cases.append((far, pool))
        for s, pl in cases:
            want = A.assess(s, layout, f[None], vf, pool=pl)
            got = A.assess_frame(s, layout, parts, pool=pl, reach=reach)
            assert got.status.tolist() == want.status.tolist(), name
            np.testing.assert_allclose(got.misfit, want.misfit, rtol=1e-9, atol=0)
            np.testing.assert_allclose(got.weight, want.weight, rtol=1e-9, atol=0)
            kinds.add(int(got.status[0]))
    # every verdict was reached: a pose, an implausible chi2, no magnet, outside the volume
    assert {A.BAD_FIT, A.NO_MAGNET, A.OUTSIDE} <= kinds and any(k > 0 for k in kinds)


def test_tracker_fast_path_gives_the_general_paths_track():
    rng = np.random.default_rng(8)
    layout = Layout.grid(4, 5, 0.03)
    t = np.linspace(0, 2 * np.pi, 120)
    pos = np.stack([0.02 * np.cos(t), 0.02 * np.sin(t), 0.03 + 0.005 * np.sin(3 * t)], axis=1)
    axis = np.stack([np.cos(t), np.sin(t), np.ones_like(t)], axis=1) / np.sqrt(2)
    field = simulate(layout, pos, axis, rng)
    field[40:50] = layout.noise * rng.normal(size=field[40:50].shape)  # the magnet taken away: a lost track
    fast = Tracker(layout, xtol=0.05)
    slow = Tracker(layout, xtol=0.05)
    slow._frame_path = False  # the batched solver and the general acceptance test
    a, b = fast.run(field), slow.run(field)
    assert a.status.tolist() == b.status.tolist()
    assert (a.status[40:50] == A.NO_MAGNET).all() and (a.status[55:] > 0).all()
    np.testing.assert_allclose(a.position, b.position, rtol=0, atol=1e-9)
    np.testing.assert_allclose(a.chi2, b.chi2, rtol=1e-8)
    np.testing.assert_allclose(fast._misfit, slow._misfit, rtol=1e-8, atol=0)
