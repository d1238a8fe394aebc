"""A simulated twin of a jig recording (for tests of the code paths only: a twin is not the recording).

A 4 × 4 array of MLX90393 at 30 mm pitch whose firmware reports x and y swapped (the layout says
``axes = "y,x,z"``), a magnet whose nominal moment is 15 % high, the sensors' own gains, tilts, offsets
and placement errors and the Earth's field; 40 static poses at one height from a hole jig whose frame
is the array's within a fraction of a millimetre, in 4 files of 10: the magnet along ±x, along ±y,
along +z, and a line scan; each file's first row without the magnet (its truth row empty).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from magloc.layout import Layout, dump_layout, load_layout
from magloc.localize.calibration.reference import ToolFrame
from magloc.sim.simulate import ErrorSizes
from magloc.sim.tracked import SetupErrors, simulate_tracked
from magloc.tables import write_samples, write_truth

MOMENT = 0.022  # A·m²: a 3 × 3 mm NdFeB cylinder
HEIGHT = 0.022  # m above the sensors


def _poses(rng):
    xy = rng.uniform(-0.040, 0.040, (27, 2))
    files = []
    for k, axis in enumerate(([1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0])):
        a = np.tile(axis, (9, 1))
        if k < 2:
            a[1::2] *= -1  # ±x, ±y
        files.append((np.column_stack([xy[9 * k : 9 * k + 9], np.full(9, HEIGHT)]), a))
    line = np.column_stack([np.linspace(-0.04, 0.04, 9), np.zeros(9), np.full(9, HEIGHT)])
    files.append((line, np.tile([0.0, 0.0, 1.0], (9, 1))))
    return files


def write_jig_twin(folder: Path, seed: int = 20) -> tuple[Path, list[Path], list[Path]]:
    """The layout and the 4 samples and truth files in ``folder``; returns their paths."""
    rng = np.random.default_rng(seed)
    folder.mkdir(parents=True, exist_ok=True)
    nominal = Layout.grid(4, 4, 0.030, moment=MOMENT * 1.15)  # the datasheet's noise (OSR 0, DIG_FILT 7)
    lp = folder / "jig.toml"
    dump_layout(nominal, lp)
    lp.write_text(lp.read_text().replace('units = "mm"', 'units = "mm"\naxes = "y,x,z"', 1))
    layout = load_layout(lp)
    sizes = ErrorSizes(
        offset_ut=3.0,
        gain=0.02,
        position_mm=0.3,
        misalignment_deg=1.0,
        registration_deg=0.2,
        registration_mm=0.3,
        moment=1 / 1.15 - 1,
    )
    err = SetupErrors.random(layout.n_sensors, rng, sizes)
    earth = np.array([18e-6, -5e-6, -42e-6])  # array frame, in every reading
    err = SetupErrors(
        ToolFrame(err.frame.rotation, err.frame.translation),
        err.matrix,
        err.offset + np.einsum("sij,j->si", err.matrix @ layout.rotations, earth),
        err.position,
        err.moment_factor,
    )
    samples, truths = [], []
    for k, (pos, axis) in enumerate(_poses(rng)):
        pos = np.vstack([[0.0, 0.0, 1e3], pos])  # the first row: no magnet (1 km away)
        axis = np.vstack([[0.0, 0.0, 1.0], axis])
        rec = simulate_tracked(layout, pos, axis, err, rng)
        point, taxis = rec.point.copy(), rec.axis.copy()
        point[0], taxis[0] = np.nan, np.nan
        s, t = folder / f"file{k + 1}.csv", folder / f"file{k + 1}_truth.csv"
        write_samples(s, rec.t, rec.field, layout.ids)
        write_truth(t, rec.t, point, taxis)
        samples.append(s)
        truths.append(t)
    return lp, samples, truths
