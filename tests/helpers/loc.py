"""Synthetic data and layouts for the fit, calibration, tracking and CLI tests (``grid_layout``, a fixture
for every folder through tests/conftest.py): the paper's 4×5 grid (30 mm pitch), 2 mm × 2 mm N45
magnet, 0.2 µT noise."""

import numpy as np
import pytest

from magloc.layout import Layout
from magloc.localize.fit.dipole import moment_from_cylinder
from magloc.localize.fit.unknowns import predict

NOISE = 0.2e-6


def tilted_rotations(angles):
    """(S, 3, 3) sensor rotations: about x by each row's first angle, then about z by its last (rad)."""
    out = []
    for a, _b, c in angles:
        Rx = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
        Rz = np.array([[np.cos(c), -np.sin(c), 0], [np.sin(c), np.cos(c), 0], [0, 0, 1]])
        out.append(Rz @ Rx)
    return np.array(out)


def random_axes(rng, n):
    a = rng.normal(size=(n, 3))
    return a / np.linalg.norm(a, axis=1, keepdims=True)


def random_box(rng, F, x, y, z):
    """F positions (F, 3) m uniform in ``|x'| ≤ x``, ``|y'| ≤ y``, ``z[0] ≤ z' ≤ z[1]`` (drawn x, y, z in turn)."""
    return np.column_stack([rng.uniform(-x, x, F), rng.uniform(-y, y, F), rng.uniform(*z, F)])


def simulate(layout, pos, axis, rng, noise=NOISE, moment=None, background=None):
    """Forward model plus seeded Gaussian noise: (F, S, 3) T."""
    B = predict(layout.positions, layout.rotations, pos, axis, layout.moment if moment is None else moment, background)
    return B + rng.normal(size=B.shape) * noise


@pytest.fixture(scope="session")
def grid_layout():
    return Layout.grid(4, 5, 0.030, moment=moment_from_cylinder(1.3, 2e-3, 2e-3), noise=NOISE)


def random_frames(layout, rng, F, x, y, z, **sim):
    """F poses in :func:`random_box` with random axes, and their field by :func:`simulate` (``sim``: its
    options): ``pos``, ``axis`` (F, 3) and the field (F, S, 3) T."""
    pos = random_box(rng, F, x, y, z)
    axis = random_axes(rng, F)
    return pos, axis, simulate(layout, pos, axis, rng, **sim)


def registered_tool_calibration(path, layout):
    """Write a calibration of only a registration and a tool offset (no sensor terms) for ``layout`` to
    ``path``: the calibration with which reported poses are that transform of the array-frame ones."""
    from magloc.localize.calibration.reference import ToolFrame, rotvec_matrix
    from magloc.localize.calibration.result import Calibration, dump_calibration

    S = layout.n_sensors
    frame = ToolFrame(rotvec_matrix([0.0, 0.0, 0.02]), np.array([0.001, -0.002, -0.007]), 0.005)
    cal = Calibration(
        ids=layout.ids,
        offset=np.zeros((S, 3)),
        matrix=np.broadcast_to(np.eye(3), (S, 3, 3)).copy(),
        position_correction=np.zeros((S, 3)),
        moment=None,
        frame=frame,
        fitted=("offset", "registration", "tool"),
    )
    dump_calibration(cal, path)
    return cal
