"""Poses against a truth: the figures a calibration or a recording is judged by.

:func:`score` compares a poses CSV (``magloc solve``) with its truth CSV, row by row: the median, p90 and
RMS of the position error, the gross errors (more than :data:`GROSS_MM` off), the frames without a pose,
and how honest the reported σ is (RMS error over RMS σ: about 1 when the σ is right). A frame without
a pose counts as an infinite error in the median and the p90 (a dropped frame is not a good one).
Units are the files' (mm, degrees).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from magloc.errors import InputError
from magloc.tables import read_poses, read_truth

__all__ = ["GROSS_MM", "Score", "score", "score_files"]

#: A pose farther than this from its truth is a gross error (mm).
GROSS_MM = 10.0


@dataclass(frozen=True)
class Score:
    """Figures of F frames with the magnet (mm; ``sigma_ratio`` and ``angle_median`` in 1 and degrees)."""

    frames: int
    median: float
    p90: float
    rms: float  # over the frames with a pose
    gross: int
    no_pose: int
    angle_median: float
    sigma_ratio: float  # RMS error / RMS reported sigma_pos, over the frames with a pose

    def line(self) -> str:
        return (
            f"median {self.median:.3f} mm, p90 {self.p90:.3f} mm, RMS {self.rms:.3f} mm, {self.gross} gross "
            f"(> {GROSS_MM:g} mm), {self.no_pose} without a pose of {self.frames}; angle median "
            f"{self.angle_median:.2f}°; RMS error / reported σ {self.sigma_ratio:.2f}"
        )


def score(position, axis, sigma_pos, true_position, true_axis) -> Score:
    """Figures for poses ``position`` (F, 3) mm (NaN: no pose), ``axis`` (F, 3), ``sigma_pos`` (F,) mm against
    ``true_position`` (F, 3) mm and ``true_axis`` (F, 3); truth rows of NaN (no magnet) are left out."""
    on = np.isfinite(true_position).all(axis=1)
    p, a, s = np.asarray(position, float)[on], np.asarray(axis, float)[on], np.asarray(sigma_pos, float)[on]
    q, b = np.asarray(true_position, float)[on], np.asarray(true_axis, float)[on]
    if not on.any():
        raise InputError("Input truth has no frame with the magnet to score.")
    err = np.linalg.norm(p - q, axis=1)
    has = np.isfinite(err)
    inf = np.where(has, err, np.inf)
    with np.errstate(invalid="ignore"):
        ang = np.degrees(np.arccos(np.clip(np.einsum("fi,fi->f", a, b), -1, 1)))
        ratio = np.sqrt(np.mean(err[has] ** 2)) / np.sqrt(np.mean(s[has] ** 2)) if has.any() else np.nan
    return Score(
        frames=int(on.sum()),
        median=float(np.median(inf)),
        p90=float(np.percentile(inf, 90, method="higher")),
        rms=float(np.sqrt(np.mean(err[has] ** 2))) if has.any() else np.nan,
        gross=int(np.sum(inf > GROSS_MM)),
        no_pose=int(np.sum(~has)),
        angle_median=float(np.median(np.where(has, ang, np.inf))),
        sigma_ratio=float(ratio),
    )


def score_files(poses_path, truth_path, rows=None) -> Score:
    """:func:`score` of a poses CSV against a truth CSV; ``rows`` (bool mask or index over the truth's
    rows) picks the truth rows the poses are of (``--rows odd`` of a solve)."""
    poses = read_poses(poses_path)
    truth = read_truth(truth_path)
    if rows is not None:
        truth = truth.take(rows)
    n = len(poses["t"])
    if n != len(truth.t):
        raise InputError(f"{poses_path}: {n} poses but {truth_path} has {len(truth.t)} rows to score them against.")
    off = np.flatnonzero(np.abs(poses["t"] - truth.t) > 1e-3)
    if off.size:
        raise InputError(
            f"{poses_path}: row {off[0] + 1} has t = {poses['t'][off[0]]} but the truth's has {truth.t[off[0]]}."
        )
    P = np.column_stack([poses["x"], poses["y"], poses["z"]])
    A = np.column_stack([poses["mx"], poses["my"], poses["mz"]])
    return score(P, A, poses.get("sigma_pos", np.full(n, np.nan)), truth.position * 1e3, truth.axis)
