"""`magloc study layout`: Cramér-Rao maps of a layout over a workspace, and a comparison of layouts.

For every point of a workspace grid the bound is taken at its worst over the magnet axis
(:func:`magloc.localize.fit.crlb.worst_case_crlb`), with each layout's own sensor noise and magnet moment. The
study writes heatmaps of the position and angle bound at a few heights, the volume where both
bounds are under the thresholds, and a table comparing the layouts.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from magloc.errors import InputError
from magloc.layout import Layout
from magloc.localize.fit.crlb import dipole_bias, worst_case_crlb
from magloc.studies.common import pyplot
from magloc.studies.runner import run_tasks
from magloc.validate import floats

__all__ = ["LayoutMaps", "Workspace", "bound_maps", "default_workspace", "run_layout_study"]

MM = 1e-3


@dataclass(frozen=True)
class Workspace:
    """A box of candidate magnet positions: ranges in m and the grid step in m."""

    lo: tuple[float, float, float]
    hi: tuple[float, float, float]
    step: float

    def axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Grid coordinates along x, y, z (cell centres), m."""
        out = []
        for a, b in zip(self.lo, self.hi, strict=True):
            n = max(1, int(round((b - a) / self.step)))
            out.append(a + (np.arange(n) + 0.5) * (b - a) / n)
        return tuple(out)

    @property
    def cell_volume(self) -> float:
        xs, ys, zs = self.axes()
        return float(np.prod([(b - a) / len(v) for a, b, v in zip(self.lo, self.hi, (xs, ys, zs), strict=True)]))

    def describe(self) -> str:
        lo, hi = np.array(self.lo) / MM, np.array(self.hi) / MM
        return (
            f"x {lo[0]:g}..{hi[0]:g} mm, y {lo[1]:g}..{hi[1]:g} mm, z {lo[2]:g}..{hi[2]:g} mm, "
            f"step {self.step / MM:g} mm"
        )

    @classmethod
    def parse(cls, text: str, step_mm: float) -> Workspace:
        """From ``"x0,x1,y0,y1,z0,z1"`` in mm."""
        form = "x0,x1,y0,y1,z0,z1 in mm with each min < max"
        v = floats(text, 6, "workspace", form)
        if v[0] >= v[1] or v[2] >= v[3] or v[4] >= v[5]:
            raise InputError(f"Input workspace must be {form}; instead received {text!r}.")
        return cls((v[0] * MM, v[2] * MM, v[4] * MM), (v[1] * MM, v[3] * MM, v[5] * MM), step_mm * MM)


def default_workspace(
    layouts: list[Layout],
    *,
    step: float = 5 * MM,
    margin: float = 20 * MM,
    z_range: tuple[float, float] = (10 * MM, 100 * MM),
) -> Workspace:
    """The box over all layouts' sensors (plus ``margin`` around them), ``z_range`` above the top sensor."""
    p = np.concatenate([lay.positions for lay in layouts])
    lo = p.min(axis=0) - margin
    hi = p.max(axis=0) + margin
    top = float(p[:, 2].max())
    return Workspace(
        (float(lo[0]), float(lo[1]), top + z_range[0]), (float(hi[0]), float(hi[1]), top + z_range[1]), step
    )


def _bound_chunk(task):
    layout, points, n_axes = task
    pos, ang, axis = worst_case_crlb(layout, points, n_axes=n_axes)
    # a finite magnet: what a point-dipole fit would get wrong there, at the same (worst) axis
    bias = dipole_bias(layout, points, axis) if layout.magnet.model != "dipole" else np.zeros(len(points))
    return pos, ang, bias


def bound_maps(
    layout: Layout,
    ws: Workspace,
    *,
    n_axes: int = 32,
    workers: int | None = None,
    progress: bool = True,
    desc: str = "bound map",
) -> tuple[np.ndarray, np.ndarray]:
    """Worst-case (over the axis) position and angle bound on the workspace grid.

    Returns
    -------
    pos, ang : ndarray, shape (nz, ny, nx)
        m and rad; ``inf`` where the pose is not determined.
    bias : ndarray, shape (nz, ny, nx)
        m: a point-dipole fit's error on the exact field of a finite magnet (zeros for a dipole layout),
        at the worst axis (:func:`magloc.localize.fit.crlb.dipole_bias`).
    """
    xs, ys, zs = ws.axes()
    Z, Y, X = np.meshgrid(zs, ys, xs, indexing="ij")
    pts = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
    chunks = np.array_split(pts, max(1, min(len(pts), 4 * (workers or 4), len(pts) // 64 + 1)))
    res = run_tasks(_bound_chunk, [(layout, c, n_axes) for c in chunks], workers=workers, desc=desc, progress=progress)
    pos = np.concatenate([r[0] for r in res]).reshape(Z.shape)
    ang = np.concatenate([r[1] for r in res]).reshape(Z.shape)
    bias = np.concatenate([r[2] for r in res]).reshape(Z.shape)
    return pos, ang, bias


@dataclass
class LayoutMaps:
    """Bound maps of one layout and its summary figures (lengths mm, angles degrees, volumes cm³)."""

    name: str
    layout: Layout
    pos: np.ndarray  # (nz, ny, nx), m
    ang: np.ndarray  # rad
    bias: np.ndarray | None = None  # m, a dipole fit's error for a finite magnet

    def summary(self, ws: Workspace, thr_mm: float, thr_deg: float) -> dict:
        cell = ws.cell_volume * 1e6  # cm³
        ok_p = self.pos < thr_mm * MM
        ok_a = self.ang < np.radians(thr_deg)
        xs, ys, zs = ws.axes()
        iz = int(np.argmin(np.abs(zs - (float(self.layout.positions[:, 2].max()) + 30 * MM))))
        iy, ix = int(np.argmin(np.abs(ys))), int(np.argmin(np.abs(xs)))
        return {
            "layout": self.name,
            "sensors": int(self.layout.n_sensors),
            "noise_ut": [
                float(np.median(self.layout.noise[:, :2]) * 1e6),
                float(np.median(self.layout.noise[:, 2]) * 1e6),
            ],
            "moment": float(self.layout.moment),
            "vol_pos_cm3": float(ok_p.sum() * cell),
            "vol_ang_cm3": float(ok_a.sum() * cell),
            "vol_both_cm3": float((ok_p & ok_a).sum() * cell),
            "median_pos_mm": float(np.median(self.pos) / MM),
            "median_ang_deg": float(np.degrees(np.median(self.ang))),
            "probe": [float(xs[ix] / MM), float(ys[iy] / MM), float(zs[iz] / MM)],
            "probe_pos_mm": float(self.pos[iz, iy, ix] / MM),
            "probe_ang_deg": float(np.degrees(self.ang[iz, iy, ix])),
            "model": self.layout.magnet.model,
            # where the dipole's model error exceeds the bound: there the finite model is needed
            "vol_dipole_bias_cm3": float((self.bias > self.pos).sum() * cell) if self.bias is not None else 0.0,
        }


def _slices(zs: np.ndarray, k: int = 3) -> list[int]:
    return sorted({int(round(i)) for i in np.linspace(0, len(zs) - 1, k)})


def plot_maps(m: LayoutMaps, ws: Workspace, thr_mm: float, thr_deg: float, path: Path) -> None:
    """Heatmaps (log colour) of the worst-case bounds at a few heights, threshold contour in white."""
    from matplotlib.colors import LogNorm

    plt = pyplot()
    xs, ys, zs = ws.axes()
    iz = _slices(zs)
    fig, axs = plt.subplots(2, len(iz), figsize=(3.6 * len(iz), 7.0), squeeze=False)
    fig.subplots_adjust(hspace=0.4, top=0.9)
    ext = [ws.lo[0] / MM, ws.hi[0] / MM, ws.lo[1] / MM, ws.hi[1] / MM]
    for row, (data, scale, thr, label) in enumerate(
        (
            (m.pos, 1 / MM, thr_mm, "position bound (mm RMS)"),
            (m.ang, 180 / np.pi, thr_deg, "angle bound (° RMS)"),
        )
    ):
        d = np.clip(data * scale, 1e-3, 1e4)
        vmin, vmax = float(np.nanmin(d)), float(np.nanmax(d))
        norm = LogNorm(vmin=vmin, vmax=max(vmax, vmin * 1.01))
        for col, k in enumerate(iz):
            ax = axs[row, col]
            im = ax.imshow(d[k], origin="lower", extent=ext, norm=norm, cmap="viridis", aspect="equal")
            if d[k].min() < thr < d[k].max() and min(d[k].shape) > 1:
                ax.contour(xs / MM, ys / MM, d[k], levels=[thr], colors="w", linewidths=1)
            ax.scatter(m.layout.positions[:, 0] / MM, m.layout.positions[:, 1] / MM, s=6, c="r", marker="s")
            ax.set_title(f"z = {zs[k] / MM:.0f} mm", fontsize=9)
            ax.set_xlabel("x (mm)")
            if col == 0:
                ax.set_ylabel("y (mm)")
        fig.colorbar(im, ax=axs[row, :].tolist(), label=label, shrink=0.9)
    fig.suptitle(
        f"{m.name}: Cramér-Rao bound, worst case over the magnet axis "
        f"(white: {thr_mm:g} mm / {thr_deg:g}°; red: sensors)",
        fontsize=10,
    )
    fig.savefig(path, dpi=80)
    plt.close(fig)


def plot_volume_curves(maps: list[LayoutMaps], ws: Workspace, path: Path) -> None:
    """Volume of the workspace where the position bound is under a threshold, for each layout."""
    plt = pyplot()
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    cell = ws.cell_volume * 1e6
    t_mm = np.logspace(-2, 2, 60)
    t_deg = np.logspace(-2, 2, 60)
    for m in maps:
        axs[0].plot(t_mm, [(m.pos < t * MM).sum() * cell for t in t_mm], label=m.name)
        axs[1].plot(t_deg, [(m.ang < np.radians(t)).sum() * cell for t in t_deg], label=m.name)
    for ax, lab in ((axs[0], "position bound threshold (mm RMS)"), (axs[1], "angle bound threshold (° RMS)")):
        ax.set_xscale("log")
        ax.set_xlabel(lab)
        ax.set_ylabel("workspace volume under the threshold (cm³)")
        ax.grid(True, which="both", alpha=0.3)
    axs[0].legend(fontsize=8)
    fig.suptitle(f"Usable volume, worst case over the axis ({ws.describe()})", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def _safe(name: str) -> str:
    return "".join(ch if ch.isalnum() or ch in "-_" else "_" for ch in name)


def run_layout_study(
    layouts: list[tuple[str, Layout]],
    out,
    *,
    workspace: Workspace | None = None,
    thr_mm: float = 1.0,
    thr_deg: float = 1.0,
    n_axes: int = 32,
    quick: bool = False,
    workers: int | None = None,
    progress: bool = True,
    title: str | None = None,
    command: str = "magloc study layout",
) -> list[dict]:
    """Maps, volume curves, ``report.md`` and ``summary.json`` for each layout; returns the table rows."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if workspace is None:
        workspace = default_workspace([lay for _, lay in layouts], step=(20 if quick else 5) * MM)
    if quick:
        n_axes = min(n_axes, 8)
    maps = []
    for name, lay in layouts:
        pos, ang, bias = bound_maps(
            lay, workspace, n_axes=n_axes, workers=workers, progress=progress, desc=f"bound {name}"
        )
        maps.append(LayoutMaps(name, lay, pos, ang, bias))
    rows = [m.summary(workspace, thr_mm, thr_deg) for m in maps]
    figs = []
    for m in maps:
        f = f"map_{_safe(m.name)}.png"
        plot_maps(m, workspace, thr_mm, thr_deg, out / f)
        figs.append(f)
    plot_volume_curves(maps, workspace, out / "volume.png")
    head = [
        "layout",
        "sensors",
        "noise X/Y, Z (µT)",
        f"volume pos < {thr_mm:g} mm (cm³)",
        f"volume angle < {thr_deg:g}° (cm³)",
        "volume both (cm³)",
        "median pos bound (mm)",
        "median angle bound (°)",
        "probe point (mm)",
        "pos bound at probe (mm)",
        "angle bound at probe (°)",
    ]
    lines = [
        f"# {title or 'Layout comparison: Cramér-Rao bound maps'}",
        "",
        f"Generated by `{command}`. Workspace: {workspace.describe()} "
        f"({workspace.cell_volume * 1e6 * np.prod([len(a) for a in workspace.axes()]):.0f} cm³). "
        f"Bounds are the worst case over {n_axes} magnet axes (a hemisphere; ±axis give the same bound), "
        "for the 5-DOF fit with each layout's own noise and magnet moment. The probe is the grid point "
        "nearest 30 mm above the array centre.",
        "",
        "| " + " | ".join(head) + " |",
        "|" + "---|" * len(head),
    ]
    for r in rows:
        lines.append(
            "| "
            + " | ".join(
                [
                    r["layout"],
                    str(r["sensors"]),
                    "{:.3g}, {:.3g}".format(*r["noise_ut"]),
                    f"{r['vol_pos_cm3']:.1f}",
                    f"{r['vol_ang_cm3']:.1f}",
                    f"{r['vol_both_cm3']:.1f}",
                    f"{r['median_pos_mm']:.3g}",
                    f"{r['median_ang_deg']:.3g}",
                    ",".join(f"{v:.0f}" for v in r["probe"]),
                    f"{r['probe_pos_mm']:.3g}",
                    f"{r['probe_ang_deg']:.3g}",
                ]
            )
            + " |"
        )
    for r in rows:
        if r["model"] != "dipole":
            lines += [
                "",
                f"{r['layout']}: {r['model']} magnet. A point-dipole fit's model error exceeds the position bound in "
                f"{r['vol_dipole_bias_cm3']:.1f} cm³ of the workspace: there the layout's finite model is needed.",
            ]
    lines += ["", "![volume](volume.png)", ""] + [f"![{f}]({f})" for f in figs]
    (out / "report.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    (out / "summary.json").write_text(json.dumps(rows, indent=1), encoding="utf-8")
    return rows
