"""How close two magnets may come and still be told apart: a map for ``magloc study layout``.

For each point of a horizontal plane (the workspace's middle height), two equal magnets sit at that
point ± d/2 along x, both axes vertical (the array's normal: the common case for fingertip magnets),
and the joint Cramér-Rao bound (:func:`magloc.localize.fit.crlb.joint_bound`) gives each one's position
uncertainty in the joint fit. The map holds the smallest tested separation d at which both bounds
are within the accuracy asked and neither magnet's uncertainty is inflated more than 4× by the
other's (the joint solver's too-close status); NaN where no tested separation qualifies.
"""

from __future__ import annotations

import numpy as np

from magloc.layout import Layout, MagnetSpec
from magloc.localize.fit.crlb import joint_bound
from magloc.studies.common import pyplot

__all__ = ["separation_map", "write_separation"]

MM = 1e-3
_MAX_INFLATION = 4.0  # must match magloc.localize.fit.joint.joint_lm's max_inflation default


def separation_map(layout: Layout, xs, ys, z: float, accuracy: float, seps=None):
    """Smallest separation (m) per point ``(len(ys), len(xs))`` at height ``z`` (m) for ``accuracy`` (m RMS).

    ``seps`` (m): the separations tried, ascending (default 2 to 100 mm in 2 mm steps).
    """
    seps = np.arange(2, 101, 2) * MM if seps is None else np.asarray(seps, float)
    pair = layout.replace(magnets=(MagnetSpec(layout.moment), MagnetSpec(layout.moment)))
    X, Y = np.meshgrid(np.asarray(xs, float), np.asarray(ys, float))
    centre = np.stack([X, Y, np.full(X.shape, float(z))], axis=-1)  # (ny, nx, 3)
    half = np.zeros((len(seps), 1, 1, 2, 3))
    half[:, 0, 0, 0, 0], half[:, 0, 0, 1, 0] = -seps / 2, seps / 2
    pos = centre[None, :, :, None, :] + half  # (D, ny, nx, 2, 3)
    pr, _, infl = joint_bound(pair, pos, np.broadcast_to([0.0, 0.0, 1.0], pos.shape))
    ok = (pr.max(axis=-1) <= accuracy) & (infl.max(axis=-1) <= _MAX_INFLATION)  # (D, ny, nx)
    first = np.argmax(ok, axis=0)
    return np.where(ok.any(axis=0), seps[first], np.nan)


def write_separation(layout: Layout, out, workspace, accuracy: float, name: str = "layout") -> str:
    """Plot the map to ``out/separation_<name>.png``; returns a report.md section (markdown)."""
    xs, ys, zs = workspace.axes()
    z = float(zs[len(zs) // 2])
    sep = separation_map(layout, xs, ys, z, accuracy)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 5))
    im = ax.pcolormesh(xs / MM, ys / MM, sep / MM, shading="nearest", cmap="viridis")
    ax.scatter(layout.positions[:, 0] / MM, layout.positions[:, 1] / MM, c="w", s=8, marker="s")
    ax.set(xlabel="x (mm)", ylabel="y (mm)", title=f"{name}: closest separation, z = {z / MM:.0f} mm")
    fig.colorbar(im, label=f"mm for both within {accuracy / MM:g} mm RMS")
    ax.set_aspect("equal")
    fname = f"separation_{name}.png"
    fig.savefig(out / fname, dpi=110, bbox_inches="tight")
    plt.close(fig)
    found = sep[np.isfinite(sep)]
    summary = (
        f"median {np.median(found) / MM:.0f} mm, best {found.min() / MM:.0f} mm, over {found.size} of {sep.size} points"
        if found.size
        else "no point reaches it with separations up to 100 mm"
    )
    return (
        f"\n## Two magnets: how close they may come ({name})\n\n"
        f"Two equal magnets ± d/2 along x at z = {z / MM:.0f} mm, axes vertical: the smallest d (2 mm steps) with "
        f"both joint Cramér-Rao bounds within {accuracy / MM:g} mm RMS and neither inflated more than "
        f"{_MAX_INFLATION:g}× by the other; {summary}.\n\n![separation]({fname})\n"
    )
