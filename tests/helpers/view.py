"""Helpers for tests/view (a unique module name, not conftest): synthetic solutions."""

import numpy as np

from magloc.localize.fit.solver import Solution


def solution(pos_m, axis, cov, status=1):
    k = len(pos_m)
    return Solution(
        position=np.array(pos_m, float),
        axis=np.array(axis, float),
        moment=np.full(k, 0.01),
        background=np.zeros((k, 3)),
        covariance=np.array(cov, float),
        residual_rms=np.full(k, 0.5e-6),
        chi2=np.full(k, 34.0),
        dof=np.full(k, 17.0),
        iterations=np.full(k, 3),
        status=np.full(k, status),
        names=("x", "y", "z", "theta", "phi"),
    )
