"""The view's data model: the frames the page is sent (units, K-magnet list, ellipsoid, truth lookup)."""

from __future__ import annotations

import json
import math

import numpy as np

from helpers.view import solution
from magloc.layout import Layout
from magloc.live.pipeline import PoseRecord
from magloc.view.messages import TruthTrack, frame_message, layout_message, magnets_of, status_names
from magloc.wire import protocol as P


def test_magnet_in_edge_units_with_its_1sigma_ellipsoid():
    rng = np.random.default_rng(3)
    a = rng.normal(size=(5, 5))
    cov = (a @ a.T) * 1e-8  # m², rad²
    m = magnets_of(solution([[0.01, -0.02, 0.04]], [[0, 0, 1]], [cov]))
    assert len(m) == 1 and m[0]["name"] == "m1" and m[0]["converged"]
    assert m[0]["position_mm"] == [10.0, -20.0, 40.0]
    c = np.array(m[0]["cov_mm2"])
    np.testing.assert_allclose(c, cov[:3, :3] * 1e6, rtol=1e-4)
    # The ellipsoid: R diag(r²) Rᵀ is the position covariance (mm²).
    R, r = np.array(m[0]["ellipsoid"]["rotation"]), np.array(m[0]["ellipsoid"]["radii_mm"])
    np.testing.assert_allclose(R @ np.diag(r**2) @ R.T, c, rtol=1e-3, atol=1e-6)
    assert math.isclose(m[0]["sigma_pos_mm"], math.sqrt(np.trace(c)), rel_tol=1e-4)
    assert math.isclose(m[0]["sigma_angle_deg"], math.degrees(math.sqrt(cov[3, 3] + cov[4, 4])), abs_tol=1e-5)
    assert m[0]["chi2_dof"] == 2.0


def test_k_magnets_are_a_list_and_a_lost_one_has_no_pose():
    cov = np.eye(5) * 1e-8
    sol = solution([[0, 0, 0.03], [0.01, 0, 0.03]], [[0, 0, 1], [1, 0, 0]], [cov, cov], status=1)
    sol.status[1] = -1
    m = magnets_of(sol)
    assert [x["name"] for x in m] == ["m1", "m2"]
    assert m[0]["converged"] and not m[1]["converged"] and "position_mm" not in m[1]
    # A list of one-magnet solutions reads the same way.
    assert [x["name"] for x in magnets_of([solution([[0, 0, 0.03]], [[0, 0, 1]], [cov])] * 3)] == ["m1", "m2", "m3"]


def test_status_names_worst_first():
    assert status_names(0) == []
    assert status_names(P.ST_MISSING) == ["missing"]
    assert status_names(P.ST_STALE | P.ST_SATURATED | P.ST_FILLING) == ["saturated", "stale", "filling"]


def test_truth_track_steps_hold_and_loop():
    t = np.arange(4) * 0.01
    pos = np.arange(12, dtype=float).reshape(4, 3)
    tr = TruthTrack(t, pos, np.tile([0, 0, 1.0], (4, 1)))
    assert tr.at(0.0)[0].tolist() == [0, 1, 2]
    assert tr.at(0.02)[0].tolist() == [6, 7, 8]  # exactly k·dt is step k
    assert tr.at(0.0299)[0].tolist() == [6, 7, 8]
    assert tr.at(5.0)[0].tolist() == [9, 10, 11]  # past the end: the last pose holds
    looping = TruthTrack(t, pos, tr.axis, period=0.04)
    assert looping.at(0.05)[0].tolist() == [3, 4, 5]


def test_frame_puts_fields_in_the_array_frame_and_compares_with_truth():
    rot = np.array([np.eye(3), [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]], float)  # sensor 2 turned 90° about z
    layout = Layout(ids=[3, 9], positions=[[0, 0, 0], [0.03, 0, 0]], noise=1e-7, moment=0.01, rotations=rot)
    rec = PoseRecord(7, 1.5, 20_000, 0.0, 2, solution([[0, 0, 0.04]], [[0, 0, 1]], [np.eye(5) * 1e-8]), 0.001)
    field = np.array([[1.0, 2.0, 3.0], [1.0, 0.0, 0.0]])  # sensor axes, µT
    status = np.array([0, P.ST_MISSING], np.uint8)
    truth = TruthTrack(
        np.array([0.0, 0.01, 0.02]), np.array([[0, 0, 0.03], [0, 0, 0.039], [0, 0, 0.05]]), np.tile([0, 1.0, 0], (3, 1))
    )
    msg = frame_message(rec, field, status, layout, {"rate_hz": 100.0}, truth)
    json.dumps(msg, allow_nan=False)  # valid JSON for the browser (no NaN)
    assert msg["seq"] == 7 and msg["t_us"] == 20_000
    # Sensor 2's x axis is the array's -y (rows of R are the sensor axes in the array frame).
    assert msg["sensors"]["field_ut"] == [[1.0, 2.0, 3.0], [0.0, 1.0, 0.0]]
    assert msg["sensors"]["flags"] == [[], ["missing"]]
    assert msg["truth"][0]["position_mm"] == [0.0, 0.0, 50.0]  # t_us 20 000 -> step 2
    assert math.isclose(msg["magnets"][0]["error_mm"], 10.0) and math.isclose(msg["magnets"][0]["error_deg"], 90.0)
    lay = layout_message(layout, title="t", rate_hz=30.0, has_truth=True)
    assert [s["id"] for s in lay["sensors"]] == [3, 9] and lay["sensors"][1]["position_mm"] == [30.0, 0.0, 0.0]
    assert lay["sensors"][1]["axes"] == [0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0]


def test_each_magnet_gets_its_own_truth_and_error(tmp_path):
    from argparse import Namespace

    from magloc.tables import write_truth
    from magloc.view.launch import truth_from_args

    layout = Layout(ids=[3, 9], positions=[[0, 0, 0], [0.03, 0, 0]], noise=1e-7, moment=0.01)
    cov = np.eye(5) * 1e-8
    sol = solution([[0, 0, 0.04], [0.02, 0, 0.03]], [[0, 0, 1], [1, 0, 0]], [cov, cov], status=1)
    rec = PoseRecord(1, 0.0, 0, 0.0, 2, sol, 0.001)
    t = np.array([0.0, 0.01])
    pos = np.array([[[0, 0, 0.037], [0.02, 0.004, 0.03]]] * 2)  # (T, K, 3)
    ax = np.array([[[0, 0, 1.0], [0, 1.0, 0]]] * 2)
    path = tmp_path / "truth.csv"
    write_truth(path, t, pos, ax, ("a", "b"))
    truth = truth_from_args(Namespace(truth=str(path)))
    msg = frame_message(rec, np.zeros((2, 3)), np.zeros(2, np.uint8), layout, {"rate_hz": 100.0}, truth)
    assert [x["name"] for x in msg["truth"]] == ["m1", "m2"]
    assert msg["truth"][1]["position_mm"] == [20.0, 4.0, 30.0]
    assert math.isclose(msg["magnets"][0]["error_mm"], 3.0) and math.isclose(msg["magnets"][0]["error_deg"], 0.0)
    assert math.isclose(msg["magnets"][1]["error_mm"], 4.0) and math.isclose(msg["magnets"][1]["error_deg"], 90.0)


def test_a_joint_solution_is_one_named_magnet_each_with_its_own_truth():
    from magloc.localize.fit.joint import JointSolution

    # K = 2 magnets of one frame, labels as a two-magnet layout names them; 5 unknowns each
    cov = np.zeros((1, 10, 10))
    cov[0, :5, :5] = np.eye(5) * 1e-8
    cov[0, 5:, 5:] = np.eye(5) * 4e-8
    names = tuple(f"{m}.{p}" for m in ("thumb", "index") for p in ("x", "y", "z", "theta", "phi"))
    sol = JointSolution(
        position=np.array([[[0.0, 0.0, 0.03], [0.02, 0.0, 0.04]]]),
        axis=np.array([[[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]]),
        moment=np.array([[0.01, 0.01]]),
        background=np.zeros((1, 3)),
        covariance=cov,
        residual_rms=np.array([1e-6]),
        chi2=np.array([50.0]),
        dof=np.array([50]),
        iterations=np.array([3]),
        status=np.array([1]),
        names=names,
        inflation=np.ones((1, 2)),
        labels=("thumb", "index"),
    )
    m = magnets_of(sol)
    assert [x["name"] for x in m] == ["thumb", "index"]
    assert m[0]["position_mm"] == [0.0, 0.0, 30.0] and m[1]["position_mm"] == [20.0, 0.0, 40.0]
    assert math.isclose(m[1]["sigma_pos_mm"], math.sqrt(3 * 4e-8) * 1e3, rel_tol=1e-4)
    layout = Layout(ids=[3, 9], positions=[[0, 0, 0], [0.03, 0, 0]], noise=1e-7, moment=0.01)
    rec = PoseRecord(1, 0.0, 0, 0.0, 2, sol, 0.001)
    truth = TruthTrack(np.array([0.0]), np.array([[[0, 0, 0.031], [0.02, 0, 0.038]]]), np.array([[[0, 0, 1.0]] * 2]))
    msg = frame_message(rec, np.zeros((2, 3)), np.zeros(2, np.uint8), layout, {"rate_hz": 100.0}, truth)
    assert [x["name"] for x in msg["truth"]] == ["thumb", "index"]  # the page pairs them by name
    assert math.isclose(msg["magnets"][0]["error_mm"], 1.0) and math.isclose(msg["magnets"][1]["error_mm"], 2.0)
    assert math.isclose(msg["magnets"][1]["error_deg"], 90.0)
