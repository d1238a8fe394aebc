"""`magloc study paper`: the paper's experiments in simulation, next to its numbers and the bound.

Paper: Y. Li, "Investigation of the Relationship Between Localization Accuracy and Sensor Array"
(experiments 1-3, the filter experiment, Tables 1-2, Figures 4-10). Every value the paper does not
state is an assumption listed in :data:`ASSUMPTIONS` and printed in the report.

Each *case* is one magnet pose on one board, with or without the 4-sample filter. A case simulates
``trials`` independent readings (exact finite-cylinder field, MLX90393 noise and quantization, the
firmware moving average), solves each with the engine's cold-start solver (no prior, as the
paper's linear-then-LM method), and compares the errors (paper eqs. 10 and 12) with the
Cramér-Rao bound at that pose (:mod:`magloc.localize.fit.crlb`).
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from magloc.layout import Layout
from magloc.localize.fit import crlb as crlb_mod
from magloc.localize.fit import metrics
from magloc.localize.fit.coldstart import ColdStart
from magloc.localize.fit.dipole import moment_from_cylinder
from magloc.localize.solving import solve
from magloc.sim.magnet import Cylinder
from magloc.sim.paths import static
from magloc.sim.sensor import BASE_SENS_UT, SensorConfig, effective_noise_ut
from magloc.sim.simulate import simulate
from magloc.studies.common import bound_mean_norm, mean_ci, pyplot, small_value_probability
from magloc.studies.runner import run_tasks, task_seed

__all__ = ["ASSUMPTIONS", "Case", "CaseResult", "board", "cases", "run_case", "run_paper_study"]

MM = 1e-3
# The magnet: the paper's cylinder, 2 mm long, radius 1 mm. Grade not stated: assumed N42-N45,
# Br = 1.3 T, so the moment is 6.5e-3 A·m² (the engine's default magnet).
MAGNET_DIAMETER = 2 * MM
MAGNET_LENGTH = 2 * MM
REMANENCE = 1.3
PITCH_2XN = 20 * MM  # "2 mm" read as 20 mm: 2 × 8 at 2 mm would be 2 mm × 14 mm on a 5 cm × 20 cm PCB
PITCH_4XM = 30 * MM
FILTER_WINDOW = 4  # "take data every 4 groups": 100 readings -> 25 averages of 4
HEIGHT = 30 * MM  # the paper's experiment-3 distance; used where it gives none
AXIS = (0.0, 0.0, 1.0)  # magnet standing upright, north up (not stated)
SENSOR = SensorConfig(gain_sel=7, res=(0, 0, 0), osr=0, dig_filt=7)  # 0.150/0.242 µT/LSB
SEARCH_HEIGHTS = (3 * MM, 300 * MM)  # cold-start search range over the board (covers every case)
GROSS = (10.0, 20.0)  # mm, degrees: a "gross failure"

ASSUMPTIONS = [
    (
        "Magnet",
        f"cylinder, diameter {MAGNET_DIAMETER / MM:g} mm, length {MAGNET_LENGTH / MM:g} mm (paper: "
        f"length 2 mm, radius 1 mm); grade not stated, assumed Br = {REMANENCE} T (N42-N45), moment "
        f"{moment_from_cylinder(REMANENCE, MAGNET_DIAMETER, MAGNET_LENGTH):.2e} A·m². Simulated with the exact "
        "cylinder field (magpylib); fitted with the point-dipole model, as in the paper.",
    ),
    ("Magnet axis", "upright (+z, north up) in every case; the paper does not say."),
    (
        "2×n board",
        f'2 rows × n columns, pitch {PITCH_2XN / MM:g} mm. The paper\'s "2 mm" cannot hold 2 × 8 '
        "sensors of 26 mm × 26.3 mm breakouts on its 5 cm × 20 cm PCB; 20 mm gives 20 mm × 140 mm, which fits.",
    ),
    (
        "4×m board",
        f"4 rows × m columns, pitch {PITCH_4XM / MM:g} mm (20 sensors span 90 mm × 120 mm on the "
        "16 cm × 25 cm PCB). Boards with fewer columns keep the pitch and are centred on the origin.",
    ),
    (
        "Sensor settings",
        f"MLX90393 GAIN_SEL {SENSOR.gain_sel}, RES {SENSOR.res[0]} "
        f"({BASE_SENS_UT[0]} / {BASE_SENS_UT[1]} µT/LSB XY/Z), OSR {SENSOR.osr}, DIG_FILT {SENSOR.dig_filt}.",
    ),
    (
        "Sensor noise",
        "not stated by the paper; the MLX90393 datasheet's, per axis: "
        f"{SENSOR.noise.source}: {SENSOR.sigma_ut[0]:.2f} µT X/Y, {SENSOR.sigma_ut[2]:.2f} µT Z RMS per reading "
        f"at OSR {SENSOR.osr} / DIG_FILT {SENSOR.dig_filt}. Quantization comes on top. The bound scales linearly "
        "with the noise.",
    ),
    (
        "Filter",
        f'the paper\'s "100 experiments, data every 4 groups, 25 groups": the firmware moving average '
        f"with W = {FILTER_WINDOW}, read every {FILTER_WINDOW}th sample (25 independent averages); unfiltered = "
        "25 single readings. Experiments 1-3 use the filtered data (the paper's conclusion).",
    ),
    ("Background", "no Earth field or offsets: the paper's static background is taken as subtracted."),
    (
        "Poses",
        f"filter experiment and experiment 1: above the board centre at {HEIGHT / MM:g} mm. Experiment 2 "
        "height: above the centre at 50-200 mm. Experiment 2 horizontal distance: from the board centre along "
        "the board's long axis (+y), at 50 mm height. Experiment 3: 30 mm above the board; No.3 at the centre, "
        "No.1, No.2, No.4, No.5 above the four corner sensors (x = ∓45 mm, y = ±60 mm), since Figure 10 is missing.",
    ),
    (
        "Solver",
        "magloc.localize.solving.solve in batch mode: cold start (grid search + multi-start LM) on every reading, "
        f"search heights {SEARCH_HEIGHTS[0] / MM:g}-{SEARCH_HEIGHTS[1] / MM:g} mm; the noise weights are the "
        "effective per-reading noise of each axis.",
    ),
    (
        "Metrics",
        "position error = paper eq. 10; angle = paper eq. 12 (arccos |cos θ|, sign ignored). "
        f"A gross failure is > {GROSS[0]:g} mm or > {GROSS[1]:g}° (axis sign counted), or a failed fit. Statistics "
        "are over the converged fits; a fit the solver calls converged but that lies more than 1 m from the board "
        "counts as failed (it happens only where the field is at the noise level).",
    ),
]


def board(kind: str, n: int) -> Layout:
    """The paper's boards: ``("2xn", n)`` or ``("4xm", m)``, sensors at z = 0, magnet per the assumptions."""
    moment = moment_from_cylinder(REMANENCE, MAGNET_DIAMETER, MAGNET_LENGTH)
    kw = {"moment": moment, "magnet_diameter": MAGNET_DIAMETER, "magnet_length": MAGNET_LENGTH}
    if kind == "2xn":
        return Layout.grid(2, n, PITCH_2XN, **kw)
    if kind == "4xm":
        return Layout.grid(4, n, PITCH_4XM, **kw)
    raise ValueError(kind)


@dataclass(frozen=True)
class Case:
    """One configuration: board, magnet pose, filter, and the paper's reported numbers (or None)."""

    experiment: str
    label: str
    board: tuple[str, int]
    position: tuple[float, float, float]  # m
    window: int
    paper: dict = field(default_factory=dict)  # keys pos_mean, pos_max, pos_min, ang_mean, ang_max, ang_min


def _experiment(name: str, keep, rows) -> list[Case]:
    """A case (moving-average filter on) per ``(key, label, board, position, paper keys, paper values)`` row.

    ``keep``: the keys of the quick subset, or a false value for all rows.
    """
    return [
        Case(name, label, brd, pos, FILTER_WINDOW, dict(zip(names, vals, strict=True)))
        for key, label, brd, pos, names, vals in rows
        if not keep or key in keep
    ]


def cases(quick: bool = False) -> list[Case]:
    """All cases of the study (a subset with ``quick``)."""
    c = (0.0, 0.0, HEIGHT)
    out = []
    # Filter experiment (Figures 4 and 5): both boards at their full size.
    for kind, n, pf, pu in (("2xn", 8, 14.97, 17.85), ("4xm", 5, 3.32, 12.06)):
        out.append(Case("filter", f"{kind[0]}×{n} filtered", (kind, n), c, FILTER_WINDOW, {"pos_mean": pf}))
        out.append(Case("filter", f"{kind[0]}×{n} unfiltered", (kind, n), c, 1, {"pos_mean": pu}))
    # Experiment 1 (Figures 6 and 7).
    e1 = {
        ("2xn", 3): (23.44, 18.03),
        ("2xn", 4): (15.17, 12.62),
        ("2xn", 6): (13.8, 8.0),
        ("2xn", 8): (10.0, 5.7),
        ("4xm", 2): (16.34, 11.58),
        ("4xm", 3): (10.2, 9.79),
        ("4xm", 4): (4.74, 5.75),
        ("4xm", 5): (0.72, 1.35),
    }
    means = ("pos_mean", "ang_mean")
    out += _experiment(
        "exp1",
        quick and (3, 8, 2, 5),
        (
            (n, f"{kind[0]}×{n} ({2 * n if kind == '2xn' else 4 * n} sensors)", (kind, n), c, means, v)
            for (kind, n), v in e1.items()
        ),
    )
    # Experiment 2 (Figures 8 and 9).
    heights = {50: (0.762, 2.1), 100: (2.1, 4.57), 150: (4.13, 4.7), 200: (4.77, 4.8)}
    out += _experiment(
        "exp2_height",
        quick and (50, 200),
        ((h, f"height {h} mm", ("4xm", 5), (0.0, 0.0, h * MM), means, v) for h, v in heights.items()),
    )
    horiz = {
        50: (2.46, 5.16, 1.65, 4.56, 7.52, 2.16),
        100: (4.0, 7.68, 2.48, 5.12, 11.5, 2.17),
        150: (3.7, 6.15, 1.66, 5.03, 11.32, 1.54),
        200: (4.32, 9.87, 2.16, 5.45, 12.4, 2.58),
    }
    keys = ("pos_mean", "pos_max", "pos_min", "ang_mean", "ang_max", "ang_min")
    out += _experiment(
        "exp2_horizontal",
        quick and (50, 200),
        ((d, f"horizontal {d} mm", ("4xm", 5), (0.0, d * MM, 50 * MM), keys, v) for d, v in horiz.items()),
    )
    # Experiment 3 (Tables 1 and 2, Figure 10).
    t1 = {1: (3.17, 4.68, 1.65), 2: (2.9, 4.01, 1.5), 3: (0.47, 2.21, 0.0), 4: (2.99, 4.18, 0.0), 5: (3.06, 4.35, 1.2)}
    t2 = {1: (3.7, 7.8, 0.0), 2: (3.89, 9.65, 0.0), 3: (0.92, 2.6, 0.0), 4: (3.83, 9.27, 0.0), 5: (3.87, 7.64, 0.0)}
    out += _experiment(
        "exp3",
        (),
        ((k, f"No.{k}", ("4xm", 5), (x, y, HEIGHT), keys, t1[k] + t2[k]) for k, (x, y) in EXP3_POSITIONS.items()),
    )
    return out


EXP3_POSITIONS = {
    1: (-45 * MM, 60 * MM),
    2: (45 * MM, 60 * MM),
    3: (0.0, 0.0),
    4: (-45 * MM, -60 * MM),
    5: (45 * MM, -60 * MM),
}


@dataclass
class CaseResult:
    """What one case measured. Lengths in mm, angles in degrees."""

    case: Case
    n_trials: int
    noise_ut: float  # effective per-reading noise (RMS over the axes; fit and bound use each axis's own)
    pos: list  # per-trial position error, mm
    ang: list  # per-trial angle error (eq. 12), degrees
    estimates: list  # per-trial estimated position, mm
    converged: float
    runaway: int  # solver said converged, but the pose is more than 1 m away (counted as failed)
    gross: int
    bound_pos_rms: float
    bound_ang_rms: float
    bound_pos_mean: float
    bound_ang_mean: float
    bound_pos_cov: list  # 3x3, mm²
    bound_ang_cov: list  # 2x2, deg²
    peak_field_ut: float

    def stats(self, key: str) -> dict:
        x = np.asarray(getattr(self, key), float)
        m, lo, hi = mean_ci(x)
        return {
            "mean": m,
            "ci_lo": lo,
            "ci_hi": hi,
            "max": float(np.nanmax(x)),
            "min": float(np.nanmin(x)),
            "rms": float(np.sqrt(np.nanmean(x**2))),
        }


def run_case(task) -> CaseResult:
    """Simulate and solve one case (``task = (case, trials, seed)``); module-level for worker processes."""
    case, trials, seed = task
    layout = board(*case.board)
    noise = effective_noise_ut(SENSOR, case.window)
    sigma = float(np.sqrt(np.mean(noise**2)))
    layout = layout.replace(noise=noise[None] * 1e-6)  # per axis: Z is noisier than X/Y
    steps = trials * case.window
    path = static(np.array(case.position), AXIS, n=steps)
    src = Cylinder(MAGNET_DIAMETER, MAGNET_LENGTH, REMANENCE)
    sim = simulate(layout, path, src, config=SENSOR, window=case.window, seed=seed)
    frames = sim.field_ut[case.window - 1 :: case.window] * 1e-6  # independent averages
    cold = ColdStart(layout, heights=SEARCH_HEIGHTS)
    # The bare termination status: the study measures the estimator against the bound, also where a
    # live run would call the magnet out of sight (magloc.localize.fit.acceptance).
    sol = solve(layout, frames, cold_start=cold, acceptance=False)
    truth_p = np.broadcast_to(np.array(case.position), (len(frames), 3))
    truth_a = np.broadcast_to(np.array(AXIS), (len(frames), 3))
    pos = metrics.position_error(sol.position, truth_p) / MM
    ang = np.degrees(metrics.angle_error(sol.axis, truth_a, signed_axis=False))
    ang_signed = np.degrees(metrics.angle_error(sol.axis, truth_a))
    # a "converged" fit more than 1 m from the board is a failure, not a number to average
    runaway = np.linalg.norm(sol.position, axis=1) > 1.0
    ok = sol.converged & ~runaway
    pos = np.where(ok, pos, np.nan)
    ang = np.where(ok, ang, np.nan)
    gross = int(np.sum(~ok | (pos > GROSS[0]) | (ang_signed > GROSS[1])))
    b = crlb_mod.crlb(layout, np.array(case.position)[None], np.array(AXIS)[None])
    cov_p = b.covariance[0, :3, :3] / MM**2
    cov_a = b.covariance[0, 3:5, 3:5] * (180 / math.pi) ** 2
    return CaseResult(
        case=case,
        n_trials=len(frames),
        noise_ut=sigma,
        pos=pos.tolist(),
        ang=ang.tolist(),
        estimates=(sol.position / MM).tolist(),
        converged=float(ok.mean()),
        runaway=int(runaway.sum()),
        gross=gross,
        bound_pos_rms=float(b.position_rms[0] / MM),
        bound_ang_rms=float(np.degrees(b.angle_rms[0])),
        bound_pos_mean=bound_mean_norm(cov_p),
        bound_ang_mean=bound_mean_norm(cov_a),
        bound_pos_cov=cov_p.tolist(),
        bound_ang_cov=cov_a.tolist(),
        peak_field_ut=float(np.abs(sim.field_ut).max()),
    )


# ----------------------------------------------------------------------------------------------
# verdicts: where the paper's number cannot be right under the physics

_LSB_FLOOR_UT = BASE_SENS_UT[0] / math.sqrt(12)  # finest XY step / sqrt(12): 0.043 µT


def _verdict(r: CaseResult, key: str) -> str:
    """Compare the paper's mean with the bound at our assumed noise; '' when nothing to say."""
    paper = r.case.paper.get(f"{key}_mean")
    if paper is None:
        return ""
    bound = r.bound_pos_mean if key == "pos" else r.bound_ang_mean
    if not np.isfinite(bound) or bound <= 0:
        return "bound infinite: the pose is not determined"
    need = r.noise_ut * paper / bound  # noise at which an efficient estimator's mean error = paper's
    floor = _LSB_FLOOR_UT / math.sqrt(r.case.window)
    if need < floor:
        return (
            f"below the bound unless the noise were {need:.3g} µT, under the {floor:.3g} µT "
            "quantization floor: not physically possible"
        )
    if paper < bound:
        return f"below the bound at {r.noise_ut:.2f} µT; possible only if the noise was ≤ {need:.3g} µT"
    return f"above the bound: an efficient fit gets this at {need:.3g} µT noise; otherwise model or setup errors"


def _fmt(x, nd=2) -> str:
    if x is None:
        return "–"
    if isinstance(x, float) and not math.isfinite(x):
        return "∞" if x > 0 else "–"
    ax = abs(x)
    if ax >= 1000:
        return f"{x:.3g}"
    return f"{x:.{nd}f}" if ax >= 0.01 or x == 0 else f"{x:.2g}"


def _row(r: CaseResult, key: str) -> list[str]:
    s = r.stats(key)
    p = r.case.paper
    b_rms = r.bound_pos_rms if key == "pos" else r.bound_ang_rms
    b_mean = r.bound_pos_mean if key == "pos" else r.bound_ang_mean
    return [
        r.case.label,
        _fmt(p.get(f"{key}_mean")),
        _fmt(p.get(f"{key}_max")),
        _fmt(p.get(f"{key}_min")),
        f"{_fmt(s['mean'])} [{_fmt(s['ci_lo'])}, {_fmt(s['ci_hi'])}]",
        _fmt(s["max"]),
        _fmt(s["min"]),
        _fmt(s["rms"]),
        _fmt(b_mean),
        _fmt(b_rms),
        f"{r.converged * 100:.0f} % / {r.gross}",
        _verdict(r, key),
    ]


_HEAD = {
    "pos": [
        "case",
        "paper mean (mm)",
        "paper max",
        "paper min",
        "ours mean [95 % CI] (mm)",
        "ours max",
        "ours min",
        "ours RMS",
        "bound mean (mm)",
        "bound RMS (mm)",
        "converged / gross",
        "paper vs bound",
    ],
    "ang": [
        "case",
        "paper mean (°)",
        "paper max",
        "paper min",
        "ours mean [95 % CI] (°)",
        "ours max",
        "ours min",
        "ours RMS",
        "bound mean (°)",
        "bound RMS (°)",
        "converged / gross",
        "paper vs bound",
    ],
}


def _table(results: list[CaseResult], key: str) -> str:
    lines = ["| " + " | ".join(_HEAD[key]) + " |", "|" + "---|" * len(_HEAD[key])]
    for r in results:
        lines.append("| " + " | ".join(_row(r, key)) + " |")
    return "\n".join(lines)


# ----------------------------------------------------------------------------------------------
# figures


def _errplot(ax, xs, results, key, xlabel, ylabel, label=None, color="C0"):
    st = [r.stats(key) for r in results]
    m = np.array([s["mean"] for s in st])
    lo = np.array([s["ci_lo"] for s in st])
    hi = np.array([s["ci_hi"] for s in st])
    mx = np.array([s["max"] for s in st])
    mn = np.array([s["min"] for s in st])
    ax.fill_between(xs, mn, mx, color=color, alpha=0.15, label=f"ours min–max{label or ''}")
    ax.errorbar(
        xs,
        m,
        yerr=[m - np.nan_to_num(lo, nan=m), np.nan_to_num(hi, nan=m) - m],
        fmt="o-",
        color=color,
        capsize=3,
        label=f"ours mean, 95 % CI{label or ''}",
    )
    b = [r.bound_pos_mean if key == "pos" else r.bound_ang_mean for r in results]
    ax.plot(xs, b, "--", color=color, label=f"Cramér-Rao bound (mean){label or ''}")
    pp = [r.case.paper.get(f"{key}_mean", np.nan) for r in results]
    ax.plot(xs, pp, "x", color="C3", ms=9, mew=2, label="paper (mean)" if label in (None, "", " 2×n") else None)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_yscale("log")
    ax.grid(True, which="both", alpha=0.3)


def _fig_exp1(results, key, path):
    plt = pyplot()
    fig, axs = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    unit = "mm" if key == "pos" else "°"
    name = "Localization error" if key == "pos" else "Orientation error (eq. 12)"
    for ax, kind, title in (
        (axs[0], "2xn", "(a) 2×n layout (pitch 20 mm)"),
        (axs[1], "4xm", "(b) 4×m layout (pitch 30 mm)"),
    ):
        rs = [r for r in results if r.case.experiment == "exp1" and r.case.board[0] == kind]
        xs = [(2 if kind == "2xn" else 4) * r.case.board[1] for r in rs]
        _errplot(ax, xs, rs, key, "number of sensors", f"{name} ({unit})")
        ax.set_title(title)
    axs[0].legend(fontsize=7)
    fig.suptitle(f"Experiment 1: {name.lower()} against sensor count (magnet 30 mm above the centre)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def _fig_exp2(results, exp, xkey, xlabel, path, title):
    plt = pyplot()
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    rs = [r for r in results if r.case.experiment == exp]
    xs = [xkey(r) for r in rs]
    _errplot(axs[0], xs, rs, "pos", xlabel, "Localization error (mm)")
    axs[0].set_title("(a) Localization error")
    _errplot(axs[1], xs, rs, "ang", xlabel, "Orientation error (°)")
    axs[1].set_title("(b) Orientation error")
    axs[0].legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def _fig_positions(results, kind, path, fig_no):
    plt = pyplot()
    rs = {r.case.window: r for r in results if r.case.experiment == "filter" and r.case.board[0] == kind}
    layout = board(*rs[1].case.board)
    fig = plt.figure(figsize=(10, 8))
    for col, (w, name) in enumerate(((1, "without filter"), (FILTER_WINDOW, "with filter"))):
        r = rs[w]
        est = np.array(r.estimates)
        tp = np.array(r.case.position) / MM
        ax = fig.add_subplot(2, 2, col + 1, projection="3d")
        ax.scatter(est[:, 0], est[:, 1], est[:, 2], s=10, label="estimates")
        ax.scatter(*tp, marker="*", s=120, color="C3", label="true")
        ax.scatter(
            layout.positions[:, 0] / MM,
            layout.positions[:, 1] / MM,
            layout.positions[:, 2] / MM,
            marker="s",
            s=8,
            color="0.5",
            label="sensors",
        )
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.set_zlabel("z (mm)")
        ax.set_title(f"({'ab'[col]}) {name}, space")
        if col == 0:
            ax.legend(fontsize=7)
        ax2 = fig.add_subplot(2, 2, col + 3)
        ax2.scatter(est[:, 0], est[:, 1], s=10)
        ax2.scatter(tp[0], tp[1], marker="*", s=120, color="C3")
        # 2σ ellipse of the bound in the plane
        cov = np.array(r.bound_pos_cov)[:2, :2]
        w_, v_ = np.linalg.eigh(cov)
        phi = np.linspace(0, 2 * np.pi, 100)
        ell = v_ @ (2 * np.sqrt(np.clip(w_, 0, None))[:, None] * np.stack([np.cos(phi), np.sin(phi)]))
        ax2.plot(tp[0] + ell[0], tp[1] + ell[1], "C3--", lw=1, label="bound, 2σ")
        ax2.set_xlabel("x (mm)")
        ax2.set_ylabel("y (mm)")
        ax2.set_aspect("equal", adjustable="datalim")
        ax2.set_title(f"({'cd'[col]}) {name}, plane: mean error {r.stats('pos')['mean']:.2f} mm")
        ax2.legend(fontsize=7)
        ax2.grid(alpha=0.3)
    n = rs[1].case.board[1]
    fig.suptitle(
        f"Figure {fig_no}: estimated magnet positions, {kind[0]}×{n} board, magnet "
        f"{HEIGHT / MM:g} mm above the centre, {rs[1].n_trials} readings each"
    )
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def _fig_exp3(results, path):
    plt = pyplot()
    rs = [r for r in results if r.case.experiment == "exp3"]
    layout = board("4xm", 5)
    fig, ax = plt.subplots(figsize=(6, 6.5))
    ax.scatter(layout.positions[:, 0] / MM, layout.positions[:, 1] / MM, marker="s", s=60, color="0.6", label="sensors")
    for r in rs:
        x, y = r.case.position[0] / MM, r.case.position[1] / MM
        ax.scatter(x, y, s=160, color="C2", edgecolor="k", zorder=3)
        s = r.stats("pos")
        ax.annotate(
            f"{r.case.label}\nours {s['mean']:.2f} mm\nbound {r.bound_pos_mean:.2f} mm\n"
            f"paper {r.case.paper['pos_mean']:.2f} mm",
            (x, y),
            textcoords="offset points",
            xytext=(8, 8),
            fontsize=7,
        )
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_xlim(-110, 110)
    ax.set_ylim(-110, 110)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=7)
    ax.set_title("Figure 10: magnet positions No.1–No.5, 30 mm above the 4×5 board (assumed)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


# ----------------------------------------------------------------------------------------------
# report


def _notes(results: list[CaseResult]) -> list[str]:
    out = []
    by = {(r.case.experiment, r.case.label): r for r in results}
    e3 = [r for r in results if r.case.experiment == "exp3"]
    zero_p = [r for r in e3 if r.case.paper.get("pos_min") == 0.0]
    if zero_p:
        probs = ", ".join(
            f"{r.case.label}: {small_value_probability(np.array(r.bound_pos_cov), 0.005, 25):.1e}" for r in zero_p
        )
        out.append(
            '**The "0 mm" minimum position error (Table 1) cannot be a measured error.** Any noise makes the '
            "error a continuous 3-D random vector; the chance that one of 25 errors rounds to 0.00 mm "
            f"(< 0.005 mm) at the bound's covariance is {probs}. A 0 is what one gets when the estimate is "
            "set equal to the truth (for instance a start value that never moved) or when the rounding is coarse."
        )
    if any(r.case.paper.get("ang_min") == 0.0 for r in e3):
        probs = ", ".join(
            f"{r.case.label}: {small_value_probability(np.array(r.bound_ang_cov), 0.005, 25):.1e}" for r in e3
        )
        out.append(
            "**The 0° minimum orientation error at all five positions (Table 2)** has the same problem: the "
            f"chance of an error below 0.005° in 25 readings is {probs}."
        )
    h = [r for r in results if r.case.experiment == "exp2_height"]
    if h:
        far = max(h, key=lambda r: r.case.position[2])
        out.append(
            f"**Height {far.case.position[2] / MM:.0f} mm:** the largest field at any sensor is "
            f"{far.peak_field_ut:.2f} µT (measured, incl. noise), against {far.noise_ut:.2f} µT noise per "
            f"reading; the bound on the mean error there is {_fmt(far.bound_pos_mean)} mm, while the paper "
            f"reports {far.case.paper['pos_mean']} mm. Errors far below the bound can only come from an "
            "estimator that leans on prior knowledge (e.g. an LM start near the truth that the data cannot move)."
        )
    low = [r for r in h if r.stats("pos")["rms"] > 1.5 * r.bound_pos_rms and r.peak_field_ut < 20 * r.noise_ut]
    if low:
        out.append(
            "**Far cases: our errors exceed the bound.** "
            + "; ".join(
                f"{r.case.label}: peak field {r.peak_field_ut:.2f} µT over {r.noise_ut:.2f} µT noise, RMS error "
                f"{r.stats('pos')['rms']:.3g} mm against a bound of {r.bound_pos_rms:.3g} mm, {r.gross} of "
                f"{r.n_trials} gross"
                for r in low
            )
            + ". The bound is a small-error (high signal-to-noise) limit; when the signal is a few "
            "times the noise the fit's errors are non-Gaussian and larger. The bound holds for unbiased estimators; "
            "a fit beats it only by leaning on prior knowledge (a start near the truth, a bounded search), so the "
            "paper's few-mm errors at 100-200 mm say more about its starting point than about its readings."
        )
    f_u = by.get(("filter", "2×8 unfiltered"))
    f_f = by.get(("filter", "2×8 filtered"))
    if f_u and f_f:
        out.append(
            f"**Filtering** averages {FILTER_WINDOW} readings, so the noise falls by about √{FILTER_WINDOW} = 2 and so "
            f"does the bound (2×8: {_fmt(f_u.bound_pos_mean)} → {_fmt(f_f.bound_pos_mean)} mm). The paper's "
            "2×n result (filtered worse than unfiltered in its Figure 4) cannot come from random noise; "
            "it points to a systematic error, which no filter removes."
        )
    out.append(
        "**Field noise quoted by the paper** (0.13, 1.735, 1.153 mT between filtered and unfiltered): the "
        "magnet's field at 30 mm is about 0.05 mT, so an mT-level noise would make every bound metres wide. "
        "The figures are likely µT (or refer to something other than noise); at 1.7 µT the bounds in the "
        f"tables would be about {1.735 / (results[0].noise_ut if results else 0.2):.0f} times larger."
    )
    return out


def write_report(results: list[CaseResult], out: Path, *, seed: int, trials: int, quick: bool) -> None:
    sections = [
        "# The paper's experiments in simulation",
        "",
        "Generated by `magloc study paper" + (" --quick" if quick else "") + f" --seed {seed} --trials {trials}`. "
        "Paper: Y. Li, *Investigation of the Relationship Between Localization Accuracy and Sensor Array*.",
        "",
        "For every case: the paper's number, ours (mean with its 95 % confidence interval, max, min and RMS "
        f"over {trials} independent readings, each solved from a cold start), and the Cramér-Rao bound at the "
        "pose. *Bound mean* is the mean error an efficient unbiased estimator would have (E‖e‖ for "
        "e ~ N(0, CRLB)); compare it with a mean. *Bound RMS* is √trace of the CRLB. The bound scales "
        "linearly with the sensor noise, which the paper does not give; the last column says what noise the "
        "paper's mean would need and whether that is physically possible.",
        "",
        "## Assumptions",
        "",
    ]
    sections += [f"- **{k}:** {v}" for k, v in ASSUMPTIONS]
    groups = [
        (
            "filter",
            "Filter experiment (Figures 4 and 5)",
            ["pos"],
            ["fig4_positions_2xn.png", "fig5_positions_4xm.png"],
        ),
        (
            "exp1",
            "Experiment 1: sensor count and layout (Figures 6 and 7)",
            ["pos", "ang"],
            ["fig6_exp1_position.png", "fig7_exp1_orientation.png"],
        ),
        ("exp2_height", "Experiment 2: height above the board (Figure 8)", ["pos", "ang"], ["fig8_exp2_height.png"]),
        (
            "exp2_horizontal",
            "Experiment 2: horizontal distance at 50 mm height (Figure 9)",
            ["pos", "ang"],
            ["fig9_exp2_horizontal.png"],
        ),
        (
            "exp3",
            "Experiment 3: positions No.1–No.5 at 30 mm (Tables 1 and 2, Figure 10)",
            ["pos", "ang"],
            ["fig10_exp3_positions.png"],
        ),
    ]
    for exp, title, keys, figs in groups:
        rs = [r for r in results if r.case.experiment == exp]
        if not rs:
            continue
        sections += ["", f"## {title}", ""]
        for key in keys:
            sections += [f"**{'Position error' if key == 'pos' else 'Orientation error'}**", "", _table(rs, key), ""]
        sections += [f"![{f}]({f})" for f in figs]
    sections += ["", "## Where the paper's numbers cannot be right", ""]
    sections += [f"- {n}" for n in _notes(results)]
    sections += [
        "",
        "Per-reading noise used for fit and bound: "
        + ", ".join(sorted({f"{r.noise_ut:.3f} µT (W = {r.case.window})" for r in results}))
        + ".",
        "Raw numbers: `results.json`.",
    ]
    (out / "report.md").write_text("\n".join(sections) + "\n", encoding="utf-8")


def run_paper_study(
    out,
    *,
    quick: bool = False,
    trials: int | None = None,
    seed: int = 1,
    workers: int | None = None,
    progress: bool = True,
) -> list[CaseResult]:
    """Run every case, write ``out/report.md``, the figures and ``out/results.json``; return the results."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    trials = (6 if quick else 25) if trials is None else int(trials)
    cs = cases(quick)
    tasks = [(c, trials, task_seed(seed, i)) for i, c in enumerate(cs)]
    results = run_tasks(run_case, tasks, workers=workers, desc="study paper", progress=progress)
    _fig_positions(results, "2xn", out / "fig4_positions_2xn.png", 4)
    _fig_positions(results, "4xm", out / "fig5_positions_4xm.png", 5)
    _fig_exp1(results, "pos", out / "fig6_exp1_position.png")
    _fig_exp1(results, "ang", out / "fig7_exp1_orientation.png")
    _fig_exp2(
        results,
        "exp2_height",
        lambda r: r.case.position[2] / MM,
        "height above the board (mm)",
        out / "fig8_exp2_height.png",
        "Experiment 2: error against height (4×5 board, above the centre)",
    )
    _fig_exp2(
        results,
        "exp2_horizontal",
        lambda r: r.case.position[1] / MM,
        "horizontal distance from the centre (mm)",
        out / "fig9_exp2_horizontal.png",
        "Experiment 2: error against horizontal distance (4×5 board, 50 mm high)",
    )
    _fig_exp3(results, out / "fig10_exp3_positions.png")
    write_report(results, out, seed=seed, trials=trials, quick=quick)
    payload = [{**asdict(r), "pos_stats": r.stats("pos"), "ang_stats": r.stats("ang")} for r in results]
    (out / "results.json").write_text(json.dumps(payload, indent=1, default=float), encoding="utf-8")
    return results
