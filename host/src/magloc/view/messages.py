"""What the page is sent: the array once, then one frame per display tick (pure functions, no I/O).

Units at this edge (the page): mm, µT, degrees, unit axes; every key names its unit. The frame holds a
*list* of magnets (name, position, axis, covariance, 1σ ellipsoid) so the page draws K magnets the same
way it draws one. Must match ``static/view.js`` (the keys it reads).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from magloc.layout import Layout
from magloc.wire import protocol as P

__all__ = ["TruthTrack", "frame_message", "layout_message", "magnets_of", "status_names"]

# Status bits of a DATA frame (SPEC §3.2.1), worst first: the page colours a sensor by the first one set.
_BITS = (
    (P.ST_MISSING, "missing"),
    (P.ST_CHIP_ERROR, "chip_error"),
    (P.ST_SATURATED, "saturated"),
    (P.ST_STALE, "stale"),
    (P.ST_RESET, "reset"),
    (P.ST_FILLING, "filling"),
)


def status_names(byte: int) -> list[str]:
    """The names of the SPEC §3.2.1 bits set in one sensor's status byte (worst first)."""
    return [name for mask, name in _BITS if byte & mask]


def _r(v, nd: int = 4):
    """A float rounded for JSON, or None when it is not finite (JSON has no NaN)."""
    v = float(v)
    return round(v, nd) if math.isfinite(v) else None


def _rl(a, nd: int = 4) -> list:
    return [_r(x, nd) for x in np.asarray(a, float).ravel()]


@dataclass(frozen=True)
class TruthTrack:
    """A known magnet path: the pose at firmware time ``t`` (s), for the page's truth and error plot.

    ``t`` (T,) s ascending, ``position`` (T, 3) m, ``axis`` (T, 3) unit, or (T, K, 3) for K magnets in the
    layout's order (the page's ``m1``, ``m2``, ...); the pose of step ``k`` holds from
    ``t[k]`` to ``t[k+1]`` (as a virtual board's field steps do). ``period`` s: the path repeats (a
    looping virtual board); None: the last pose holds.
    """

    t: np.ndarray
    position: np.ndarray
    axis: np.ndarray
    period: float | None = None

    @classmethod
    def from_board(cls, vb) -> TruthTrack:
        """From a :class:`magloc.vboard.board.VirtualBoard` with a magnet path."""
        period = vb.n_steps * vb.dt_us * 1e-6 if vb.loop else None
        return cls(np.asarray(vb.truth_t), np.asarray(vb.truth_position), np.asarray(vb.truth_axis), period)

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """``(position (3,) m, axis (3,))`` at firmware time ``t`` s ((K, 3) each for K magnets)."""
        if self.period:
            t = t % self.period
        # 1 ns slack: a board time of exactly k·dt is step k, whatever the float rounding of t.
        k = int(np.searchsorted(self.t, t + 1e-9, side="right")) - 1
        k = min(max(k, 0), len(self.t) - 1)
        return self.position[k], self.axis[k]


def layout_message(layout: Layout, *, title: str, rate_hz: float, has_truth: bool) -> dict:
    """The array, sent once per connection: sensor ids, positions (mm) and axes (rows: the sensor's
    x, y, z axes in the array frame)."""
    rot = layout.rotations if layout.rotations is not None else np.broadcast_to(np.eye(3), (layout.n_sensors, 3, 3))
    diameter = (layout.magnet_diameter or 0.005) * 1e3
    length = (layout.magnet_length or 0.005) * 1e3
    return {
        "type": "layout",
        "title": title,
        "display_rate_hz": rate_hz,
        "has_truth": has_truth,
        "magnet_size_mm": {"diameter": _r(diameter, 3), "length": _r(length, 3)},
        "sensors": [
            {"id": int(sid), "position_mm": _rl(layout.positions[k] * 1e3, 3), "axes": _rl(rot[k], 5)}
            for k, sid in enumerate(layout.ids)
        ],
    }


def magnets_of(solution) -> list[dict]:
    """One dict per magnet of a :class:`magloc.localize.fit.solver.Solution` (one row per magnet; a list
    of solutions is read as one magnet each; a :class:`magloc.localize.fit.joint.JointSolution` of one
    frame gives one per magnet, named by its label, in the layout's order): mm, unit axis, mm² covariance,
    its 1σ ellipsoid (``radii_mm`` along the columns of ``rotation``), degrees."""
    names = None
    if hasattr(solution, "labels"):  # a joint solution of K named magnets (one frame): one row each, by name
        names = list(solution.labels)
        solution = [solution.magnet_solution(k) for k in range(solution.n_magnets)]
    sols = list(solution) if isinstance(solution, (list, tuple)) else [solution]
    rows = [(s, j) for s in sols for j in range(len(s))]
    out = []
    for k, (s, j) in enumerate(rows):
        ok = bool(s.status[j] > 0)
        m = {"name": names[k] if names else f"m{k + 1}", "converged": ok}
        if ok:
            cov = np.asarray(s.covariance[j][:3, :3], float) * 1e6  # m² -> mm²
            w, v = np.linalg.eigh(0.5 * (cov + cov.T))
            m.update(
                position_mm=_rl(s.position[j] * 1e3),
                axis=_rl(s.axis[j], 5),
                cov_mm2=[_rl(row, 6) for row in cov],
                ellipsoid={"radii_mm": _rl(np.sqrt(np.clip(w, 0, None)), 5), "rotation": [_rl(r, 5) for r in v]},
                sigma_pos_mm=_r(math.sqrt(max(float(np.trace(cov)), 0.0)), 5),
                sigma_angle_deg=_r(math.degrees(math.sqrt(max(s.covariance[j][3, 3] + s.covariance[j][4, 4], 0))), 5),
                moment_am2=_r(s.moment[j], 6),
            )
        chi2, dof = float(s.chi2[j]), float(s.dof[j])
        m["chi2_dof"] = _r(chi2 / dof if dof > 0 else float("nan"), 4)
        m["residual_rms_ut"] = _r(s.residual_rms[j] * 1e6, 4)
        out.append(m)
    return out


def _angle_deg(a, b) -> float:
    return math.degrees(math.acos(min(1.0, abs(float(np.dot(a, b))))))


def frame_message(rec, field_ut, status, layout: Layout, stats: dict, truth: TruthTrack | None = None) -> dict:
    """One display frame from the newest pose record.

    ``rec`` a :class:`magloc.live.pipeline.PoseRecord`; ``field_ut`` (N, 3) µT in each sensor's own
    axes and ``status`` (N,) uint8, both in the layout's sensor order; ``stats`` the status figures
    (see :class:`magloc.view.server.ViewServer`). The field arrows are sent in the array frame.
    """
    f = np.asarray(field_ut, float)
    if layout.rotations is not None:
        f = np.einsum("sji,sj->si", layout.rotations, f)  # sensor axes -> array frame (R is orthonormal)
    mags = magnets_of(rec.solution)
    msg = {
        "type": "frame",
        "seq": int(rec.seq),
        "t": _r(rec.t, 6),
        "t_us": int(rec.t_us),
        "n_valid": int(rec.n_valid),
        "magnets": mags,
        "sensors": {
            "field_ut": [_rl(row, 3) for row in f],
            "status": [int(b) for b in status],
            "flags": [status_names(int(b)) for b in status],
        },
        "status": stats,
        "truth": None,
    }
    if truth is not None:
        ps, axs = (np.reshape(x, (-1, 3)) for x in truth.at(rec.t_us * 1e-6))
        msg["truth"] = []
        for k, (p, a) in enumerate(zip(ps, axs, strict=True)):
            m = mags[k] if k < len(mags) else None
            # the truth of magnet k has its estimate's name (the page pairs them by name)
            name = m["name"] if m is not None else f"m{k + 1}"
            msg["truth"].append({"name": name, "position_mm": _rl(p * 1e3), "axis": _rl(a, 5)})
            if m is not None and m["converged"]:
                m["error_mm"] = _r(float(np.linalg.norm(np.array(m["position_mm"]) - p * 1e3)), 4)
                m["error_deg"] = _r(_angle_deg(m["axis"], a), 4)
    return msg
