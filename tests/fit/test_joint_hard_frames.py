"""The K = 3 cold start on the two frames of benchmarks/multi.py (seed 21) it ended in a wrong minimum on
(issue 23), stored in tests/data/cold3_hard_frames.json: each move that finds their global minimum, and the
whole cold start. "Global minimum": the chi² of the fit started at the true poses."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from magloc.layout import Layout, MagnetSpec
from magloc.localize.fit import joint as J
from magloc.localize.fit.unknowns import Unknowns

M = 6.5e-3
NOISE = 0.2e-6
DATA = json.loads((Path(__file__).resolve().parents[1] / "data" / "cold3_hard_frames.json").read_text())
LAYOUT = Layout.grid(4, 5, 0.030, noise=NOISE, moment=M, magnets=tuple(MagnetSpec(M) for _ in range(3)))


def frame(n):
    f = next(f for f in DATA["frames"] if f["frame"] == n)
    return np.array([f["field"]]), np.array([f["position"]]), np.array([f["axis"]])


def worst_error_mm(sol, pos):
    """Largest position error over the magnets (mm) under the best matching of fits to magnets."""
    import itertools

    return 1e3 * min(
        np.linalg.norm(sol.position[0, list(p)] - pos[0], axis=-1).max() for p in itertools.permutations(range(3))
    )


@pytest.fixture(scope="module")
def cold():
    return J.checked_cold_start(LAYOUT, Unknowns())


@pytest.mark.parametrize("n", [3989, 5831])
def test_the_cold_start_finds_the_global_minimum(cold, n):
    field, pos, ax = frame(n)
    ref = J.joint_lm(LAYOUT, field, pos, ax)
    sol = J.cold_joint(LAYOUT, field, None, Unknowns(), cold)
    assert sol.status[0] > 0
    assert sol.chi2[0] <= ref.chi2[0] + 0.1, (sol.chi2, ref.chi2)
    assert worst_error_mm(sol, pos) < 5.0


def test_a_doubtful_frame_is_peeled_again_from_the_joint_fit(cold):
    """Frame 3989: the first pass and the wide retry end 9 chi² above the global minimum (p 0.045, so no
    reseed); the peel from the joint fit's strongest magnet gets there."""
    field, pos, ax = frame(3989)
    ref = J.joint_lm(LAYOUT, field, pos, ax)
    first = J.cold_joint(LAYOUT, field, None, Unknowns(), cold, reseed=0)  # no reseed, so no re-peel either
    assert first.chi2[0] > ref.chi2[0] + 5 and worst_error_mm(first, pos) > 10
    again = J._repeel(LAYOUT, field, None, Unknowns(), cold, first, np.array([0]), {})
    assert again.chi2[0] <= ref.chi2[0] + 0.1 and worst_error_mm(again, pos) < 5.0


def test_a_split_is_undone_by_dropping_a_magnet(cold):
    """Frame 5831: two fits on the near magnet, a far one unexplained; re-finding one magnet with the
    others subtracted puts it back beside them, dropping it and refitting the others first does not."""
    field, pos, ax = frame(5831)
    ref = J.joint_lm(LAYOUT, field, pos, ax)
    first = J.cold_joint(LAYOUT, field, None, Unknowns(), cold, reseed=0, wide=False)
    assert first.chi2[0] > 2 * ref.chi2[0] and worst_error_mm(first, pos) > 20
    fixed = J._reseed(LAYOUT, field, None, Unknowns(), cold, first, np.array([0]), {})
    assert fixed.chi2[0] <= ref.chi2[0] + 0.1 and worst_error_mm(fixed, pos) < 5.0
