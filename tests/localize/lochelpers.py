"""Helpers for tests/localize (not conftest.py, so no clash with other folders' conftest). Shared synthetic data: "
"the paper's 4×5 grid (30 mm pitch), 2 mm × 2 mm N45 magnet, 0.2 µT noise."""

import numpy as np
import pytest

from magloc.layout import Layout
from magloc.localize.model import moment_from_cylinder
from magloc.localize.pose import predict

NOISE = 0.2e-6


def random_axes(rng, n):
    a = rng.normal(size=(n, 3))
    return a / np.linalg.norm(a, axis=1, keepdims=True)


def simulate(layout, pos, axis, rng, noise=NOISE, moment=None, background=None):
    """Forward model plus seeded Gaussian noise: (F, S, 3) T."""
    B = predict(layout.positions, layout.rotations, pos, axis, layout.moment if moment is None else moment, background)
    return B + rng.normal(size=B.shape) * noise


@pytest.fixture(scope="session")
def grid_layout():
    return Layout.grid(4, 5, 0.030, moment=moment_from_cylinder(1.3, 2e-3, 2e-3), noise=NOISE)
