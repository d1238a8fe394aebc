"""Calibration against a reference: each term recovered within its stated uncertainty; poses in the user's frame;
cross-validated term choice; clear errors on bad input."""

import numpy as np
import pytest

from helpers.loc import registered_tool_calibration
from magloc.cli import main
from magloc.errors import InputError, LocalizationError
from magloc.layout import Layout, dump_layout
from magloc.localize.calibration.crossval import cross_validate
from magloc.localize.calibration.reference import ToolFrame, kabsch, matrix_rotvec, rotvec_matrix
from magloc.localize.calibration.result import (
    apply_calibration,
    dump_calibration,
    fit_calibration,
    load_calibration,
    user_frame,
)
from magloc.localize.calibration.terms import Known
from magloc.localize.fit.solver import levenberg_marquardt
from magloc.sim.simulate import ErrorSizes
from magloc.sim.tracked import SetupErrors, simulate_tracked
from magloc.tables import read_poses, write_samples, write_truth


def _two_kinds():
    """A 4×5 board of two sensor kinds (low- and high-noise, alternating)."""
    lay = Layout.grid(4, 5, 0.030, moment=6.5e-3)
    kinds = tuple("a" if i % 2 == 0 else "b" for i in range(20))
    noise = np.where(np.array(kinds) == "a", 0.05e-6, 0.25e-6)
    return lay.replace(noise=noise, groups=kinds)


def _poses(rng, n, z=(0.02, 0.05)):
    p = np.column_stack([rng.uniform(-0.04, 0.04, (n, 2)), rng.uniform(*z, n)])
    a = rng.normal(size=(n, 3))
    a[:, 2] = -np.abs(a[:, 2]) - 0.5
    return p, a / np.linalg.norm(a, axis=1, keepdims=True)


@pytest.fixture(scope="module")
def tracked():
    rng = np.random.default_rng(12)
    lay = _two_kinds()
    P, A = _poses(rng, 320)
    err = SetupErrors.random(
        20,
        rng,
        ErrorSizes(
            registration_deg=1.5,
            registration_mm=15,
            along_mm=6,
            across_mm=1.5,
            tilt_deg=1.0,
            misalignment_deg=1.5,
            gain=0.02,
            offset_ut=2,
            moment=0.05,
            drift_ut=0.3,
        ),
    )
    rec = simulate_tracked(lay, P, A, err, rng)
    return lay, rec, err


TERMS = ("offset", "affine", "moment", "tilt", "registration", "tool", "background")


@pytest.fixture(scope="module")
def calibrated(tracked):
    lay, rec, err = tracked
    cal = fit_calibration(
        lay, rec.field[::2], rec.point[::2], rec.axis[::2], terms=TERMS, estimate_noise_from_residual=True
    )
    return cal


def _within(est, true, sigma, k=4.0):
    """|est − true| ≤ k σ (4σ: a test over many parameters must not fail by chance)."""
    z = np.abs(np.asarray(est) - np.asarray(true)) / np.asarray(sigma)
    assert np.all(z <= k), f"worst {z.max():.2f} σ"
    return z


def test_each_term_recovered_within_its_uncertainty(tracked, calibrated):
    lay, rec, err = tracked
    cal = calibrated
    s = cal.sigma
    # the gauge: the moment carries the sensors' common scale (mean diagonal of the matrices is 1)
    scale = np.einsum("sii->", err.matrix) / (3 * lay.n_sensors)
    _within(cal.moment, lay.moment * err.moment_factor * scale, s["moment"])
    _within(cal.frame.along, err.frame.along, s["along"])
    _within(cal.frame.across, err.frame.across, s["across"])
    _within(cal.frame.translation, err.frame.translation, s["translation"])
    dR = np.linalg.norm(matrix_rotvec(cal.frame.rotation.T @ err.frame.rotation))
    assert dR <= 4 * np.sqrt(3) * s["rotation"]
    _within(cal.frame.tilt, err.frame.tilt, s["tilt"])
    z = _within(cal.matrix, err.matrix / scale, s["matrix"], k=5.0)
    assert np.sqrt(np.mean(z**2)) < 1.5  # the stated σ are honest on average, not just loose
    # the offsets carry the mean of the drift over the frames fitted (the drift's gauge)
    mean_drift = rec.background[::2].mean(axis=0)[lay.group_index]
    _within(cal.offset, err.offset + np.einsum("sij,sj->si", err.matrix, mean_drift), s["offset"], k=5.0)
    # noise estimated per sensor kind from the residual
    for g, true in (("a", 0.05e-6), ("b", 0.25e-6)):
        sel = np.array(lay.groups) == g
        assert np.median(cal.noise[sel]) == pytest.approx(true, rel=0.15)


def test_positions_recovered_without_registration():
    rng = np.random.default_rng(3)
    lay = Layout.grid(4, 5, 0.030, moment=6.5e-3, noise=0.1e-6)
    P, A = _poses(rng, 300, z=(0.012, 0.03))
    err = SetupErrors.random(20, rng, ErrorSizes(position_mm=0.3, offset_ut=1))
    rec = simulate_tracked(lay, P, A, err, rng)
    cal = fit_calibration(lay, rec.field, rec.point, rec.axis, terms=("offset", "positions"))
    z = _within(cal.position_correction, err.position, cal.sigma["position_correction"], k=5.0)
    assert np.sqrt(np.mean(z**2)) < 1.5


def test_solve_after_calibration_reaches_the_bound_in_the_reference_frame(tracked, calibrated):
    lay, rec, err = tracked
    cal = calibrated
    field, lay_c = apply_calibration(lay, rec.field[1::2], cal)
    c0, u0 = cal.frame.to_array(rec.point[1::2], rec.axis[1::2])
    from magloc.localize.fit.unknowns import Unknowns

    sol = levenberg_marquardt(lay_c, field, c0 + 1e-3, u0, unknowns=Unknowns(fit_background=True))
    user, desc = user_frame(sol, cal)
    assert desc == "reference frame, tracked point and axis"
    err_ref = np.linalg.norm(user.position - rec.point[1::2], axis=1)
    # the bound of the array-frame fit with the true noise and a per-frame background (the drift)
    from magloc.localize.fit.crlb import crlb

    bound = crlb(lay, rec.magnet_position[1::2], rec.magnet_axis[1::2], fit_background=True).position_rms
    ratio = np.sqrt(np.mean(err_ref**2)) / np.sqrt(np.mean(bound**2))
    assert ratio <= 1.2
    raw, _ = user_frame(sol, cal, "array", "magnet")
    np.testing.assert_array_equal(raw.position, sol.position)


def test_tool_frame_round_trip_and_kabsch():
    rng = np.random.default_rng(0)
    f = ToolFrame(
        rotvec_matrix([0.01, -0.02, 0.03]), np.array([0.01, 0.0, -0.007]), 0.0077, np.zeros(2), np.array([0.01, -0.02])
    )
    c = rng.normal(size=(10, 3)) * 0.05
    u = rng.normal(size=(10, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    q, a = f.to_reference(c, u)
    c2, u2 = f.to_array(q, a)
    np.testing.assert_allclose(c2, c, atol=1e-12)
    np.testing.assert_allclose(u2, u, atol=1e-10)
    R = rotvec_matrix([0.3, 0.1, -0.2])
    np.testing.assert_allclose(kabsch(c, c @ R.T), R, atol=1e-12)


def test_cross_validation_prefers_the_terms_the_setup_needs(tracked):
    lay, rec, err = tracked
    F = 120
    sets = [
        ("offset", "registration", "tool"),
        ("offset", "affine", "moment", "tilt", "registration", "tool", "background"),
    ]
    rows, best, _ = cross_validate(lay, rec.field[:F], np.ones((F, 20), bool), Known(rec.point[:F], rec.axis[:F]), sets)
    assert best == sets[1]
    assert rows[1].position_median < 0.5 * rows[0].position_median
    assert rows[1].residual < rows[0].residual


def test_undeterminable_terms_refused_by_name():
    rng = np.random.default_rng(5)
    lay = Layout.grid(4, 5, 0.030, moment=6.5e-3)
    P, A = _poses(rng, 40)
    A[:] = [0.0, 0.0, -1.0]  # the axis never changes: the tool offset along it is the registration's z
    rec = simulate_tracked(lay, P, A, SetupErrors.random(20, rng, ErrorSizes(along_mm=5)), rng)
    with pytest.raises(LocalizationError, match="cannot determine|too poorly"):
        fit_calibration(lay, rec.field, rec.point, rec.axis, terms=("offset", "registration", "tool"))
    with pytest.raises(LocalizationError, match="give only"):
        fit_calibration(lay, rec.field[:2], rec.point[:2], rec.axis[:2], terms=("offset", "affine", "positions"))


def test_calibration_file_round_trip(tmp_path, tracked, calibrated):
    lay, *_ = tracked
    path = tmp_path / "cal.toml"
    dump_calibration(calibrated, path)
    back = load_calibration(path, lay)
    np.testing.assert_allclose(back.matrix, calibrated.matrix, atol=1e-8)
    np.testing.assert_allclose(back.offset, calibrated.offset, atol=1e-12)
    np.testing.assert_allclose(back.frame.rotation, calibrated.frame.rotation, atol=1e-11)
    np.testing.assert_allclose(back.frame.translation, calibrated.frame.translation, atol=1e-9)
    assert back.frame.along == pytest.approx(calibrated.frame.along, abs=1e-9)
    assert back.has_frame and back.fitted == calibrated.fitted
    np.testing.assert_allclose(back.noise, calibrated.noise, atol=1e-12)  # written to 1e-6 µT


# ----------------------------------------------------------------------------------------------
# the command line


@pytest.fixture(scope="module")
def files(tmp_path_factory, tracked):
    lay, rec, _ = tracked
    d = tmp_path_factory.mktemp("cal")
    dump_layout(lay, d / "lay.toml")
    t = np.arange(len(rec.point)) * 0.1
    write_samples(d / "even.csv", t[::2], rec.field[::2], lay.ids)
    write_truth(d / "even_truth.csv", t[::2], rec.point[::2], rec.axis[::2])
    write_samples(d / "odd.csv", t[1::2], rec.field[1::2], lay.ids)
    write_truth(d / "odd_truth.csv", t[1::2], rec.point[1::2], rec.axis[1::2])
    return d


def _solve(d, out, *extra):
    argv = ["solve", "--layout", str(d / "lay.toml"), "--samples", str(d / "odd.csv"), "--calibration"]
    return main([*argv, str(d / "cal.toml"), "--out", str(d / out), *extra])


def test_cli_calibrate_then_solve_in_the_reference_frame(files, tracked, capsys):
    d = files
    lay, rec, _ = tracked
    args = ["--layout", str(d / "lay.toml"), "--samples", str(d / "even.csv"), "--truth", str(d / "even_truth.csv")]
    assert main(["calibrate", *args, "--out", str(d / "cal.toml"), "--fit", ",".join(TERMS)]) == 0
    err = capsys.readouterr().err
    assert "registration" in err and "tool point" in err and "±" in err
    assert _solve(d, "poses.csv") == 0
    text = (d / "poses.csv").read_text()
    assert "frame: reference frame, tracked point and axis" in text.splitlines()[0]
    p = read_poses(d / "poses.csv")
    e = np.linalg.norm(np.column_stack([p["x"], p["y"], p["z"]]) * 1e-3 - rec.point[1::2], axis=1)
    assert np.median(e) < 1e-3 and np.sum(e > 0.01) == 0
    assert _solve(d, "raw.csv", "--frame", "array", "--point", "magnet") == 0
    assert "frame: array frame, magnet centre and axis" in (d / "raw.csv").read_text().splitlines()[0]


def _err(capsys, argv):
    assert main(argv) != 0
    return capsys.readouterr().err


def test_cli_bad_input(files, tmp_path, capsys):
    d = files
    base = [
        "calibrate",
        "--layout",
        str(d / "lay.toml"),
        "--samples",
        str(d / "even.csv"),
        "--out",
        str(tmp_path / "c.toml"),
    ]
    # truth rows that do not match the samples
    assert "row by row" in _err(capsys, [*base, "--truth", str(d / "odd_truth.csv"), "--fit", "offset"])
    short = tmp_path / "short.csv"
    short.write_text("\n".join((d / "even_truth.csv").read_text().splitlines()[:5]) + "\n")
    assert "row by row" in _err(capsys, [*base, "--truth", str(short), "--fit", "offset"])
    # a truth frame with NaN
    lines = (d / "even_truth.csv").read_text().splitlines()
    lines[3] = ",".join(lines[3].split(",")[:2] + ["nan"] + lines[3].split(",")[3:])
    nan = tmp_path / "nan.csv"
    nan.write_text("\n".join(lines) + "\n")
    msg = _err(capsys, [*base, "--truth", str(nan), "--fit", "offset"])
    assert "magloc:" in msg and "nan" in msg.lower()
    # an orientation without a position
    q = tmp_path / "q.csv"
    q.write_text("t,mx,my,mz,qw,qx,qy,qz\n0.0,0,0,1,1,0,0,0\n")
    assert "without a position" in _err(capsys, [*base, "--truth", str(q), "--fit", "offset"])
    # an unknown term
    assert "must be one of" in _err(capsys, [*base, "--truth", str(d / "even_truth.csv"), "--fit", "offset,wobble"])
    assert not (tmp_path / "c.toml").exists()  # nothing written on any error


def test_too_few_poses_refused(files, tmp_path, capsys):
    d = files
    few_s, few_t = tmp_path / "s.csv", tmp_path / "t.csv"
    few_s.write_text("\n".join((d / "even.csv").read_text().splitlines()[:4]) + "\n")
    few_t.write_text("\n".join((d / "even_truth.csv").read_text().splitlines()[:4]) + "\n")
    msg = _err(
        capsys,
        [
            "calibrate",
            "--layout",
            str(d / "lay.toml"),
            "--samples",
            str(few_s),
            "--truth",
            str(few_t),
            "--out",
            str(tmp_path / "c.toml"),
            "--fit",
            "offset,affine,positions,registration,tool",
        ],
    )
    assert "unknowns" in msg and "equations" in msg


def test_group_used_by_one_sensor_refused():
    lay = Layout.grid(2, 2, 0.03)
    with pytest.raises(InputError, match="group 'x' has only one sensor"):
        lay.replace(groups=("x", "y", "y", "y"))


def test_replay_reports_the_reference_frame_with_a_registration(tmp_path):
    """One transform step on the live path: replay's poses = registration ∘ tool of the array-frame poses."""
    from pathlib import Path

    from magloc.layout import load_layout

    data = Path(__file__).resolve().parents[1] / "data"
    frame = registered_tool_calibration(tmp_path / "cal.toml", load_layout(data / "grid4x5.toml")).frame
    base = ["replay", str(data / "circle_4x5.bin"), "--layout", str(data / "grid4x5.toml"), "--quiet"]
    assert main([*base, "--out", str(tmp_path / "raw.csv"), "--frame", "array", "--point", "magnet"]) == 0
    assert main([*base, "--out", str(tmp_path / "ref.csv"), "--calibration", str(tmp_path / "cal.toml")]) == 0
    assert "frame: reference frame, tracked point and axis" in (tmp_path / "ref.csv").read_text().splitlines()[0]
    raw, ref = read_poses(tmp_path / "raw.csv"), read_poses(tmp_path / "ref.csv")
    p = np.column_stack([raw["x"], raw["y"], raw["z"]]) * 1e-3
    a = np.column_stack([raw["mx"], raw["my"], raw["mz"]])
    q, b = frame.to_reference(p, a)
    np.testing.assert_allclose(np.column_stack([ref["x"], ref["y"], ref["z"]]) * 1e-3, q, atol=2e-8)
    np.testing.assert_allclose(np.column_stack([ref["mx"], ref["my"], ref["mz"]]), b, atol=2e-7)


def test_simulate_cli_tracked_setup(tmp_path):
    """`magloc simulate` with a registration and a tool: the truth is the tracker's, 15 mm from the magnet's."""
    from pathlib import Path

    from magloc.tables import read_truth

    data = Path(__file__).resolve().parents[1] / "data"
    argv = [
        "simulate",
        "--layout",
        str(data / "grid4x5.toml"),
        "--path",
        "random:-30,-30,20:30,30,50",
        "--axis",
        "random",
    ]
    extra = ["--steps", "50", "--registration", "1.5,15", "--tool-offset", "6", "--drift", "0.3", "--seed", "4"]
    out = [*argv, *extra, "--out", str(tmp_path / "s.csv")]
    assert main([*out, "--truth", str(tmp_path / "t.csv")]) == 0
    assert (
        main(
            [
                *argv,
                "--steps",
                "50",
                "--seed",
                "4",
                "--layout-noise",
                "--out",
                str(tmp_path / "s0.csv"),
                "--truth",
                str(tmp_path / "t0.csv"),
            ]
        )
        == 0
    )
    shifted, plain = read_truth(tmp_path / "t.csv"), read_truth(tmp_path / "t0.csv")
    d = np.linalg.norm(shifted.position - plain.position, axis=1)
    assert np.all((d > 0.005) & (d < 0.025))  # 15 mm shift, 1.5° turn over ≤ 60 mm, 6 mm tool


def test_quaternion_truth_gives_the_across_offset_in_the_tool_frame(tracked):
    """The tool's orientations (the simulator's: a swing without twist) give the across offset as the swing
    frame does without them; the tool's mean roll from the swing frame is then zero."""
    lay, rec, err = tracked
    sl = slice(0, 160)
    plain = fit_calibration(lay, rec.field[sl], rec.point[sl], rec.axis[sl], terms=TERMS)
    with_q = fit_calibration(
        lay, rec.field[sl], rec.point[sl], rec.axis[sl], terms=TERMS, quaternion=rec.quaternion[sl]
    )
    _within(plain.frame.across, err.frame.across, plain.sigma["across"])
    _within(with_q.frame.across, err.frame.across, with_q.sigma["across"])
    assert abs(with_q.frame.roll) < np.radians(1) and with_q.roll_spread < np.radians(1)
    assert plain.roll_spread is None and plain.frame.reference_axis is not None


def test_a_tool_turning_about_its_axis_is_calibrated_with_its_orientations():
    """A tool turned 20° RMS about its axis: with the truth's quaternions the across offset is found in the
    tool's frame and the turn is measured; without them the fit can only average it."""
    rng = np.random.default_rng(31)
    lay = _two_kinds()
    P, A = _poses(rng, 240)
    err = SetupErrors.random(
        20, rng, ErrorSizes(registration_deg=1.0, registration_mm=10, along_mm=6, across_mm=2.0, offset_ut=1)
    )
    rec = simulate_tracked(lay, P, A, err, rng, roll_deg=20.0)
    terms = ("offset", "registration", "tool")
    with_q = fit_calibration(lay, rec.field, rec.point, rec.axis, terms=terms, quaternion=rec.quaternion)
    plain = fit_calibration(lay, rec.field, rec.point, rec.axis, terms=terms)
    _within(with_q.frame.across, err.frame.across, with_q.sigma["across"])
    assert with_q.roll_spread == pytest.approx(np.radians(20), rel=0.15)
    assert np.linalg.norm(plain.frame.across - err.frame.across) > 5 * np.linalg.norm(
        with_q.frame.across - err.frame.across
    )


def test_robust_loss_is_not_dragged_by_tracker_dropouts(tracked):
    """10 of 160 truth frames 15 mm off (a tracker dropout): soft-L1 keeps the registration, least squares does not."""
    from magloc.localize.calibration.terms import fit_terms

    lay, rec, err = tracked
    sl = slice(0, 160)
    point = rec.point[sl].copy()
    point[::16] += np.array([0.015, 0.0, 0.0])
    known = Known(point, rec.axis[sl])
    terms = ("offset", "affine", "moment", "tilt", "registration", "tool", "background")
    robust = fit_terms(lay, rec.field[sl], known, terms)
    plain = fit_terms(lay, rec.field[sl], known, terms, loss="linear", base=robust.state.frame)
    e_robust = np.linalg.norm(robust.state.frame.translation - err.frame.translation)
    e_plain = np.linalg.norm(plain.state.frame.translation - err.frame.translation)
    assert e_robust < 0.2e-3 and e_plain > 3 * e_robust


def test_rows_even_and_odd_split_one_recording_as_separate_files_would(files, tracked, tmp_path, capsys):
    """--rows even on the whole recording calibrates as the even-rows file does; --rows odd solves the odd rows."""
    lay, rec, _ = tracked
    d = files
    t = np.arange(len(rec.point)) * 0.1
    write_samples(tmp_path / "all.csv", t, rec.field, lay.ids)
    write_truth(tmp_path / "all_truth.csv", t, rec.point, rec.axis)
    fit = ["--layout", str(d / "lay.toml"), "--fit", "offset,gain,registration,tool"]
    whole = ["--samples", str(tmp_path / "all.csv"), "--truth", str(tmp_path / "all_truth.csv")]
    split = ["--samples", str(d / "even.csv"), "--truth", str(d / "even_truth.csv")]
    assert main(["calibrate", *fit, *whole, "--rows", "even", "--out", str(tmp_path / "a.toml")]) == 0
    assert main(["calibrate", *fit, *split, "--out", str(tmp_path / "b.toml")]) == 0
    assert (tmp_path / "a.toml").read_text() == (tmp_path / "b.toml").read_text()
    solve = ["solve", "--layout", str(d / "lay.toml"), "--calibration", str(tmp_path / "a.toml"), "--no-progress"]
    assert (
        main([*solve, "--samples", str(tmp_path / "all.csv"), "--rows", "odd", "--out", str(tmp_path / "p.csv")]) == 0
    )
    p = read_poses(tmp_path / "p.csv")
    np.testing.assert_allclose(p["t"], t[1::2], atol=1e-6)
    # the streaming tracker keeps the file's row parity across its blocks
    stream = [*solve, "--samples", str(tmp_path / "all.csv"), "--rows", "odd", "--mode", "track", "--chunk-rows", "7"]
    assert main([*stream, "--out", str(tmp_path / "q.csv")]) == 0
    np.testing.assert_allclose(read_poses(tmp_path / "q.csv")["t"], t[1::2], atol=1e-6)
    capsys.readouterr()


def test_truth_header_variants_and_mistakes_on_the_acceptance_path(files, tracked, tmp_path, capsys):
    lay, rec, _ = tracked
    d = files
    base = ["calibrate", "--layout", str(d / "lay.toml"), "--samples", str(d / "even.csv")]
    base += ["--out", str(tmp_path / "c.toml"), "--fit", "offset,registration,tool"]
    lines = (d / "even_truth.csv").read_text().splitlines()
    # a tracker's export: capitalized names with units, and the tool's orientation
    a = rec.axis[::2]  # the tool's orientation: the swing of its z axis onto the tracked axis
    q = np.column_stack([1 + a[:, 2], -a[:, 1], a[:, 0], np.zeros(len(a))])
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    variant = tmp_path / "variant.csv"
    rows = [f"{ln},{','.join(map(str, qq))}" for ln, qq in zip(lines[2:], q, strict=True)]
    variant.write_text("\n".join(["T (s),X [mm],Y [mm],Z [mm],MX,MY,MZ,QW,QX,QY,QZ", *rows]) + "\n")
    assert main([*base, "--truth", str(variant)]) == 0
    # missing columns: the message names them and the expected header
    bad = tmp_path / "bad.csv"
    bad.write_text("\n".join(["time,px,py,pz,mx,my,mz", *lines[2:]]) + "\n")
    msg = _err(capsys, [*base, "--truth", str(bad)])
    assert "missing truth column(s) t, x, y, z" in msg and "t,x,y,z,mx,my,mz" in msg
    # an incomplete orientation
    partial = tmp_path / "partial.csv"
    partial.write_text("\n".join(["t,x,y,z,mx,my,mz,qw,qx", *[f"{ln},1,0" for ln in lines[2:]]]) + "\n")
    assert "needs all of qw,qx,qy,qz" in _err(capsys, [*base, "--truth", str(partial)])
    # the odd truth against the even samples: rows mismatched
    assert "row by row" in _err(capsys, [*base[:-2], "--fit", "offset", "--truth", str(d / "odd_truth.csv")])
    # a layout without groups: the drift is one background for all sensors, and the user is told
    plain = tmp_path / "plain.toml"
    dump_layout(lay.replace(groups=None), plain)
    args = ["calibrate", "--layout", str(plain), "--samples", str(d / "even.csv"), "--truth", str(d / "even_truth.csv")]
    assert main([*args, "--out", str(tmp_path / "p.toml"), "--fit", "offset,registration,tool,background"]) == 0
    assert "names no sensor groups" in capsys.readouterr().err


def test_calibrate_fits_with_one_blas_thread(files, monkeypatch):
    """The fit runs under one BLAS thread (magloc.localize.calibration.threads): OpenBLAS's threads wait on a
    busy machine."""
    import threadpoolctl

    import magloc.cli.calibrate as cmd

    seen = []
    monkeypatch.setattr(cmd, "_fit", lambda *a: seen.extend(i["num_threads"] for i in threadpoolctl.threadpool_info()))
    d = files
    args = ["--layout", str(d / "lay.toml"), "--samples", str(d / "even.csv"), "--truth", str(d / "even_truth.csv")]
    assert main(["calibrate", *args, "--out", str(d / "unused.toml")]) == 0
    assert seen and set(seen) == {1}


def test_simulate_cli_writes_the_tools_orientation_and_a_kinds_gain(files, tracked, tmp_path, capsys):
    """`magloc simulate` for a tracked set-up: --tool-orientation adds qw,qx,qy,qz (z axis = the tracked axis),
    --kind-gain scales one kind's axes, an unknown kind is refused by name."""
    from magloc.localize.calibration.reference import quaternion_matrix
    from magloc.tables import read_samples, read_truth

    lay, rec, _ = tracked
    d = files
    base = ["simulate", "--layout", str(d / "lay.toml"), "--path", "random:-30,-30,25:30,30,45", "--steps", "20"]
    base += ["--layout-noise", "--noiseless", "--seed", "3"]
    out = ["--out", str(tmp_path / "s.csv"), "--truth", str(tmp_path / "t.csv")]
    assert main([*base, "--tool-offset", "6", "--tool-orientation", "--tool-roll", "10", *out]) == 0
    tr = read_truth(tmp_path / "t.csv")
    assert tr.quaternion is not None
    np.testing.assert_allclose(quaternion_matrix(tr.quaternion)[:, :, 2], tr.axis, atol=1e-6)
    plain = read_samples(tmp_path / "s.csv", lay).field
    assert main([*base, "--tool-offset", "6", "--kind-gain", "b:1,1,0.94", *out]) == 0
    scaled = read_samples(tmp_path / "s.csv", lay).field
    kind_b = np.array(lay.groups) == "b"
    np.testing.assert_allclose(scaled[:, kind_b, 2], 0.94 * plain[:, kind_b, 2], rtol=1e-3, atol=2e-10)
    np.testing.assert_allclose(scaled[:, ~kind_b], plain[:, ~kind_b], atol=2e-10)
    capsys.readouterr()
    assert main([*base, "--kind-gain", "mmc:1,1,0.94", *out]) == 1
    assert "must be one of the layout's groups (a, b)" in capsys.readouterr().err
