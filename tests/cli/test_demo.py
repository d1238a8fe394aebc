"""The demo's pose error against the truth: a flipped axis is 180°, not 0°."""

import pytest

from magloc.cli.demo import pose_error


def test_demo_pose_error_counts_a_flipped_axis():
    d = {"x": 1.0, "y": 2.0, "z": 42.0, "mx": 0.0, "my": 0.0, "mz": -1.0}
    err, ang = pose_error(d, [0.001, 0.002, 0.040], [0.0, 0.0, 1.0])
    assert err == pytest.approx(2.0) and ang == pytest.approx(180.0)
    d.update(mx=0.6, mz=0.8)
    assert pose_error(d, [0.001, 0.002, 0.042], [0.0, 0.0, 1.0]) == pytest.approx((0.0, 36.8698976))
