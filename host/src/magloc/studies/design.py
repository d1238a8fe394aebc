"""`magloc study design`: choose sensor positions that minimize a Fisher-information criterion.

Given a candidate set (a plane grid, several planes, or a hemispherical shell) and a target
workspace, greedy selection adds, one sensor at a time, the candidate that most improves the
criterion, evaluated at target poses = workspace points × magnet axes:

- ``A``: trace of the position block of the Cramér-Rao covariance (mean squared position error
  of an efficient estimator, m²);
- ``D``: −log det of the 5×5 Fisher information (volume of the uncertainty ellipsoid);

aggregated by ``mean`` or ``worst`` (max) over the target poses. Per-candidate information comes
from :func:`magloc.localize.fit.crlb.fisher_information` on one-sensor layouts, so the physics is the engine's.
A weak prior (100 mm on position, 1 rad on the axis angle) keeps the first steps, with fewer than
two sensors, well defined; it is far below what two sensors contribute.
Greedy selection of a submodular-like criterion is not guaranteed optimal; a Fedorov-style exchange
pass (swap one chosen sensor for one unchosen while it improves) follows.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from magloc.errors import InputError
from magloc.layout import Layout
from magloc.localize.fit.crlb import fibonacci_hemisphere, fisher_information
from magloc.studies.runner import Progress

__all__ = ["DesignResult", "candidates", "evaluate", "greedy_design", "run_design_study", "target_poses"]

MM = 1e-3
_PRIOR = np.diag([1 / 0.1**2] * 3 + [1.0, 1.0])  # information of the weak prior (m⁻², rad⁻²)


def candidates(
    kind: str,
    *,
    extent: float = 0.12,
    pitch: float = 0.01,
    planes=(0.0,),
    radius: float = 0.08,
    n_shell: int = 200,
    center=(0.0, 0.0, 0.0),
) -> np.ndarray:
    """Candidate sensor positions (N, 3), m.

    ``plane``: a square grid ``extent`` wide at z = 0 with ``pitch`` spacing; ``planes``: the same grid
    at each height in ``planes``; ``shell``: ``n_shell`` points on the lower hemisphere of radius
    ``radius`` around ``center`` (a bowl under the workspace).
    """
    if kind in ("plane", "planes"):
        zs = (0.0,) if kind == "plane" else tuple(planes)
        n = int(round(extent / pitch)) + 1
        g = (np.arange(n) - (n - 1) / 2) * pitch
        X, Y = np.meshgrid(g, g)
        return np.concatenate([np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, z)]) for z in zs])
    if kind == "shell":
        h = fibonacci_hemisphere(n_shell)
        h[:, 2] *= -1
        return np.asarray(center, float) + radius * h
    msg = f"Input candidates must be one of 'plane', 'planes', 'shell'; instead received {kind!r}."
    raise InputError(msg)


def target_poses(ws, n_axes: int) -> tuple[np.ndarray, np.ndarray]:
    """Workspace grid points × ``n_axes`` hemisphere axes: positions and axes, each (P, 3)."""
    xs, ys, zs = ws.axes()
    Z, Y, X = np.meshgrid(zs, ys, xs, indexing="ij")
    pts = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
    axes = fibonacci_hemisphere(n_axes)
    P = np.repeat(pts, n_axes, axis=0)
    A = np.tile(axes, (len(pts), 1))
    return P, A


def _criterion(info: np.ndarray, kind: str, agg: str) -> np.ndarray:
    """Criterion for information matrices (..., P, 5, 5) -> (...)."""
    if kind == "A":
        cov = np.linalg.inv(info)
        v = np.einsum("...ii->...", cov[..., :3, :3])
    else:
        v = -np.linalg.slogdet(info)[1]
    return v.mean(axis=-1) if agg == "mean" else v.max(axis=-1)


@dataclass
class DesignResult:
    """The chosen sensors and the criterion after each greedy step."""

    positions: np.ndarray  # (n, 3) m, in the order chosen
    chosen: np.ndarray  # indices into the candidate set
    history: list  # criterion value after each addition
    exchange_swaps: int
    criterion: str
    aggregate: str


def greedy_design(
    candidate_pos: np.ndarray,
    n_sensors: int,
    poses: tuple[np.ndarray, np.ndarray],
    *,
    moment: float,
    noise,
    criterion: str = "A",
    aggregate: str = "mean",
    exchange: bool = True,
    progress: bool = True,
) -> DesignResult:
    """Greedy (then exchange) selection of ``n_sensors`` of the candidates.

    Parameters
    ----------
    candidate_pos : ndarray, shape (N, 3)
        m.
    n_sensors : int
    poses : (positions, axes), each (P, 3)
        Target poses.
    moment : float
        A·m².
    noise : float or array_like, shape (3,)
        T RMS, for every axis or per sensor axis (x, y, z); the same for every sensor.
    criterion : {'A', 'D'}
    aggregate : {'mean', 'worst'}
    """
    if criterion not in ("A", "D") or aggregate not in ("mean", "worst"):
        msg = f"Input criterion/aggregate must be A|D and mean|worst; instead received {criterion!r}, {aggregate!r}."
        raise InputError(msg)
    N = len(candidate_pos)
    if not 2 <= n_sensors <= N:
        msg = f"Input sensors must be 2..{N} (the candidate count); instead received {n_sensors!r}."
        raise InputError(msg)
    P, A = poses
    bar = Progress(N + n_sensors, "design", enabled=progress)
    per = np.empty((N, len(P), 5, 5))
    for i in range(N):  # one-sensor layouts: the engine computes each sensor's information
        one = Layout(ids=[0], positions=candidate_pos[i : i + 1], noise=np.reshape(noise, (1, -1)), moment=moment)
        per[i] = fisher_information(one, P, A)
        bar.update()
    info = np.broadcast_to(_PRIOR, (len(P), 5, 5)).copy()
    chosen: list[int] = []
    history = []
    free = np.ones(N, bool)
    for _ in range(n_sensors):
        idx = np.flatnonzero(free)
        vals = np.array([_criterion(info + per[j], criterion, aggregate) for j in idx])
        j = int(idx[np.argmin(vals)])
        chosen.append(j)
        free[j] = False
        info = info + per[j]
        history.append(float(vals.min()))
        bar.update()
    swaps = 0
    if exchange:
        best = history[-1]
        for _ in range(3 * n_sensors):  # bounded passes
            improved = False
            for k in range(len(chosen)):
                base = info - per[chosen[k]]
                idx = np.flatnonzero(free)
                vals = np.array([_criterion(base + per[j], criterion, aggregate) for j in idx])
                if vals.min() < best * (1 - 1e-9):
                    j = int(idx[np.argmin(vals)])
                    free[chosen[k]] = True
                    free[j] = False
                    chosen[k] = j
                    info = base + per[j]
                    best = float(vals.min())
                    swaps += 1
                    improved = True
            if not improved:
                break
        history.append(best)
    return DesignResult(candidate_pos[chosen], np.array(chosen), history, swaps, criterion, aggregate)


def evaluate(
    layout: Layout, poses: tuple[np.ndarray, np.ndarray], criterion: str = "A", aggregate: str = "mean"
) -> float:
    """The design criterion of any layout at the target poses (same prior as the design)."""
    info = fisher_information(layout, poses[0], poses[1]) + _PRIOR
    return float(_criterion(info, criterion, aggregate))


def _grid_baseline(n_sensors: int, ws, moment: float, noise):
    """The most nearly square regular grid with ``n_sensors`` spanning the workspace, or None (a line)."""
    nx = max(d for d in range(1, int(math.isqrt(n_sensors)) + 1) if n_sensors % d == 0)
    ny = n_sensors // nx
    if nx == 1:
        return None
    pitch = (ws.hi[0] - ws.lo[0]) / (ny - 1) if ny > 1 else 0.03
    return f"grid {nx}x{ny} ({pitch * 1e3:.0f} mm)", Layout.grid(nx, ny, pitch, moment=moment, noise=noise)


def run_design_study(
    out,
    candidate_pos: np.ndarray,
    n_sensors: int,
    ws,
    *,
    candidate_kind: str,
    n_axes: int,
    moment: float,
    noise,
    criterion: str = "A",
    aggregate: str = "mean",
    compare=(),
    progress: bool = True,
    command: str = "magloc study design",
    **report,
) -> tuple[Layout, list[dict]]:
    """Design a layout, write ``out/layout.toml`` and a report comparing it with ``compare``.

    Parameters
    ----------
    candidate_pos : ndarray, shape (N, 3)
        Candidate sensor positions, m (see :func:`candidates`).
    ws : magloc.studies.layout_maps.Workspace
        Target workspace (m).
    candidate_kind : str
        Named in the report; ``'plane'`` also adds the regular grid with the same count to the comparison.
    compare : sequence of (name, Layout)
        Further layouts to compare the design with.
    moment : float
        A·m².
    noise : float or array_like, shape (3,)
        T RMS, for every axis or per sensor axis (x, y, z).
    progress, command
        Progress bars (of the design and of the report); the command line the report records.
    **report
        Further options of the report, passed on to :func:`magloc.studies.layout_maps.run_layout_study`
        with its defaults (``thr_mm``, ``thr_deg``, ``quick``, ``workers``).

    Returns
    -------
    (Layout, list of dict)
        The designed layout and the comparison rows of :func:`run_layout_study`.
    """
    from magloc.layout import dump_layout
    from magloc.studies.layout_maps import Workspace, run_layout_study

    poses = target_poses(ws, n_axes)
    kw = {"moment": moment, "noise": noise, "criterion": criterion, "aggregate": aggregate}
    res = greedy_design(candidate_pos, n_sensors, poses, progress=progress, **kw)
    lay = Layout(ids=np.arange(n_sensors), positions=res.positions, noise=np.reshape(noise, (1, -1)), moment=moment)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    dump_layout(lay, out / "layout.toml")
    layouts = [("designed", lay), *compare]
    baseline = _grid_baseline(n_sensors, ws, moment, noise) if candidate_kind == "plane" else None
    if baseline is not None:
        layouts.append(baseline)
    rows = run_layout_study(
        layouts,
        out,
        workspace=Workspace(ws.lo, ws.hi, ws.step),
        n_axes=n_axes,
        progress=progress,
        title=f"Designed layout: {n_sensors} sensors, {criterion}-optimal "
        f"({aggregate} over the target), candidates: {candidate_kind}",
        command=command,
        **report,
    )
    with open(out / "report.md", "a", encoding="utf-8") as fh:
        notes = _design_notes(res, layouts, poses, ws, n_axes, len(candidate_pos), candidate_kind, **kw)
        fh.write("\n".join(notes) + "\n")
    return lay, rows


def _criterion_shown(v: float, criterion: str) -> float:
    """The criterion as reported: mm RMS for A, −log det for D."""
    return math.sqrt(v) * 1e3 if criterion == "A" else v


def _noise_text(noise) -> str:
    """Noise (T, scalar or (3,) x, y, z) for the report, µT."""
    n = np.broadcast_to(np.asarray(noise, float), (3,)) * 1e6
    return f"{n[0]:.3g} µT X/Y, {n[2]:.3g} µT Z"


def _design_notes(res, layouts, poses, ws, n_axes, n_cand, kind, *, moment, noise, criterion, aggregate) -> list[str]:
    unit = "mm RMS" if criterion == "A" else "−log det"
    hist = [_criterion_shown(h, criterion) for h in res.history]
    n = len(res.positions)
    return [
        "",
        "## Design",
        "",
        f"Candidates: {n_cand} ({kind}); target: {ws.describe()} × {n_axes} axes "
        f"({len(poses[0])} poses); moment {moment:.3g} A·m², noise {_noise_text(noise)}.",
        f"Criterion after each greedy addition ({unit}): " + ", ".join(f"{h:.3g}" for h in hist[:n]),
        f"Exchange pass: {res.exchange_swaps} swaps, final {hist[-1]:.3g}.",
        "",
        f"The criterion ({unit}, {aggregate} over the target poses) for each compared layout: "
        + ", ".join(
            f"{name}: {_criterion_shown(evaluate(lay, poses, criterion, aggregate), criterion):.3g}"
            for name, lay in layouts
        )
        + ".",
        "",
        "Chosen positions (mm): " + "; ".join(",".join(f"{v:.0f}" for v in p * 1e3) for p in res.positions),
        "",
        "The layout is in `layout.toml` (no wiring; add `channel`/`address` before `magloc flash`).",
    ]
