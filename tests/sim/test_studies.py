"""The studies: report and figures exist with the expected tables; the bound behaves physically."""

import json
import re

import numpy as np
import pytest

from magloc.cli import main
from magloc.layout import Layout, dump_layout
from magloc.localize.crlb import worst_case_crlb
from magloc.studies.runner import run_tasks, task_seed

pytest.importorskip("matplotlib")


def _square(x):
    return x * x


def test_runner_order_and_seeds_do_not_depend_on_workers():
    tasks = list(range(7))
    assert run_tasks(_square, tasks, workers=1, progress=False) == run_tasks(_square, tasks, workers=2, progress=False)
    assert task_seed(1, 3) == task_seed(1, 3) != task_seed(1, 4)


def _table_header(report: str, first: str) -> list[str]:
    for line in report.splitlines():
        if line.startswith(f"| {first} |"):
            return [c.strip() for c in line.strip("|").split("|")]
    raise AssertionError(f"no table starting with {first!r}")


def test_study_paper_quick(tmp_path):
    out = tmp_path / "paper"
    assert main(["study", "paper", "--out", str(out), "--quick", "--workers", "2", "--no-progress"]) == 0
    report = (out / "report.md").read_text(encoding="utf-8")
    for title in (
        "Filter experiment",
        "Experiment 1",
        "Experiment 2: height",
        "Experiment 2: horizontal",
        "Experiment 3",
        "Assumptions",
        "Where the paper's numbers cannot be right",
    ):
        assert title in report
    head = _table_header(report, "case")
    for col in (
        "paper mean (mm)",
        "paper max",
        "paper min",
        "ours mean [95 % CI] (mm)",
        "ours max",
        "ours min",
        "bound mean (mm)",
        "bound RMS (mm)",
        "paper vs bound",
    ):
        assert col in head
    for n in (4, 5, 6, 7, 8, 9, 10):
        fig = next(out.glob(f"fig{n}_*.png"))
        assert fig.stat().st_size > 10_000
        assert f"]({fig.name})" in report
    res = json.loads((out / "results.json").read_text())
    by = {r["case"]["label"]: r for r in res}
    # the paper's Table 1 centre value is reported next to ours
    assert "| No.3 | 0.47 | 2.21 | 0.00 |" in report
    # physics: the far case is far worse than the near one, and our mean stays near the bound when informative
    assert by["height 200 mm"]["bound_pos_rms"] > 50 * by["height 50 mm"]["bound_pos_rms"]
    no3 = by["No.3"]
    assert no3["pos_stats"]["rms"] < 3 * no3["bound_pos_rms"]
    assert "0 mm" in report and "not physically possible" in report


def test_study_layout_quick_and_bound_volume(tmp_path):
    a, b = tmp_path / "g4x5.toml", tmp_path / "g2x3.toml"
    dump_layout(Layout.grid(4, 5, 0.03), a)
    dump_layout(Layout.grid(2, 3, 0.03), b)
    out = tmp_path / "lay"
    assert (
        main(
            [
                "study",
                "layout",
                "--layout",
                str(a),
                "--compare",
                str(b),
                "--out",
                str(out),
                "--quick",
                "--workers",
                "1",
                "--no-progress",
            ]
        )
        == 0
    )
    report = (out / "report.md").read_text(encoding="utf-8")
    head = _table_header(report, "layout")
    assert head[:6] == [
        "layout",
        "sensors",
        "noise (µT)",
        "volume pos < 1 mm (cm³)",
        "volume angle < 1° (cm³)",
        "volume both (cm³)",
    ]
    for f in ("volume.png", "map_g4x5.png", "map_g2x3.png"):
        assert (out / f).stat().st_size > 10_000
    rows = {r["layout"]: r for r in json.loads((out / "summary.json").read_text())}
    assert rows["g4x5"]["vol_both_cm3"] > rows["g2x3"]["vol_both_cm3"]
    assert rows["g4x5"]["median_pos_mm"] < rows["g2x3"]["median_pos_mm"]
    assert re.search(r"\| g4x5 \| 20 \|", report)


def test_bound_falls_with_more_sensors_and_rises_with_distance():
    pts = np.array([[0.0, 0.0, h] for h in (0.02, 0.04, 0.08, 0.16)])
    full = Layout.grid(4, 5, 0.03)
    prev = None
    for m in (2, 3, 4, 5):  # columns added one at a time: each set contains the previous one
        pos, ang, _ = worst_case_crlb(full.subset(range(4 * m)), pts, n_axes=16)
        assert np.all(np.diff(pos) > 0) and np.all(np.diff(ang) > 0)  # rises with distance
        if prev is not None:
            assert np.all(pos < prev[0]) and np.all(ang < prev[1])  # falls as sensors are added
        prev = (pos, ang)
    # far from the array the bound grows between r⁴ (range, from |B| ∝ r⁻³) and r⁵ (lateral, from the
    # field's variation across the aperture a, ∝ a·r⁻⁴): ×16 to ×32 per doubling
    far = worst_case_crlb(Layout.grid(4, 5, 0.03), np.array([[0, 0, 0.2], [0, 0, 0.4]]), n_axes=16)[0]
    assert 16 < far[1] / far[0] < 32


def test_study_design_quick_writes_a_layout_no_worse_than_a_grid(tmp_path):
    from magloc.layout import load_layout

    out = tmp_path / "des"
    assert (
        main(["study", "design", "--sensors", "12", "--out", str(out), "--quick", "--workers", "1", "--no-progress"])
        == 0
    )
    lay = load_layout(out / "layout.toml")
    assert lay.n_sensors == 12
    report = (out / "report.md").read_text(encoding="utf-8")
    m = re.search(r"designed: ([\d.]+), grid 3x4 \(\d+ mm\): ([\d.]+)\.", report)
    assert m and float(m.group(1)) <= float(m.group(2))
    assert (out / "map_designed.png").exists()
