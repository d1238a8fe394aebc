"""The two-magnet separation map (`magloc study layout`) and the joint bound behind it."""

import numpy as np

from magloc.cli import main
from magloc.layout import Layout, MagnetSpec, dump_layout
from magloc.localize.fit.crlb import crlb, joint_bound
from magloc.studies.separation import separation_map


def test_joint_bound_tends_to_the_single_bound_far_apart_and_inflates_close():
    lay = Layout.grid(4, 5, 0.03, noise=0.2e-6, magnets=(MagnetSpec(6.5e-3), MagnetSpec(6.5e-3)))
    far = np.array([[-0.04, -0.05, 0.03], [0.04, 0.06, 0.03]])
    pr, _, infl = joint_bound(lay, far, np.broadcast_to([0, 0, 1.0], far.shape))
    single = crlb(lay.single(0), far, [0, 0, 1.0]).position_rms
    np.testing.assert_allclose(pr, single, rtol=0.15)
    assert np.all(infl < 1.2)
    close = np.array([[0.0, 0.0, 0.04], [0.004, 0.0, 0.04]])
    pr_c, _, infl_c = joint_bound(lay, close, np.broadcast_to([0, 0, 1.0], close.shape))
    assert np.all(infl_c > 4) and np.all(pr_c > 3 * crlb(lay.single(0), close, [0, 0, 1.0]).position_rms)


def test_separation_map_grows_with_height_and_accuracy():
    lay = Layout.grid(4, 5, 0.03, noise=0.2e-6)
    xs, ys = np.array([0.0, 0.02]), np.array([0.0])
    low = separation_map(lay, xs, ys, 0.025, 1e-3)
    high = separation_map(lay, xs, ys, 0.035, 1e-3)
    loose = separation_map(lay, xs, ys, 0.035, 3e-3)
    assert np.all(np.isfinite(high)) and np.all(low < high) and np.all(loose < high)
    assert np.all(np.isnan(separation_map(lay, xs, ys, 0.05, 1e-3)))  # 1 mm is not reached 50 mm up at all


def test_study_layout_writes_the_separation_map(tmp_path):
    a = tmp_path / "g.toml"
    dump_layout(Layout.grid(4, 5, 0.03), a)
    out = tmp_path / "lay"
    args = ["study", "layout", "--layout", str(a), "--out", str(out), "--quick", "--workers", "1", "--no-progress"]
    assert main(args) == 0
    report = (out / "report.md").read_text()
    assert "## Two magnets: how close they may come (g)" in report and (out / "separation_g.png").stat().st_size > 0
