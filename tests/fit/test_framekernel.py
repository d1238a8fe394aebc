"""The compiled one-frame fit (magloc.localize.fit.framekernel) gives the numpy path's fit, and magloc says
which one runs."""

import shutil
import subprocess
import sys

import numpy as np
import pytest

from helpers.loc import tilted_rotations
from magloc.layout import Layout, MagnetSpec
from magloc.localize.fit import lm_frame as framekernel
from magloc.localize.fit.acceptance import _frame_sums
from magloc.localize.fit.dipole import dipole_field, to_sensor_frame
from magloc.localize.fit.lm import Stopping
from magloc.localize.fit.lm_frame import lm_frame_joint, lm_frame_parts


@pytest.fixture
def numpy_path(monkeypatch):
    """Run a call with the kernel switched off, as MAGLOC_KERNEL=numpy does."""

    def run(fn, *args):
        monkeypatch.setenv(framekernel.KERNEL_ENV, "numpy")
        framekernel.reset_kernel()
        try:
            return fn(*args)
        finally:
            monkeypatch.delenv(framekernel.KERNEL_ENV)
            framekernel.reset_kernel()

    return run


def _compiler():
    return shutil.which("cc") is not None


def test_the_kernel_is_built_where_a_compiler_is():
    if not _compiler():
        pytest.skip("no C compiler here: magloc runs the numpy path (tools/build_kernel.py)")
    framekernel.reset_kernel()
    assert framekernel.kernel_available(), framekernel.kernel_status()
    assert framekernel.kernel_status() == "compiled (C)"


def _frames(rng, lay, n, K=1):
    for t in range(n):
        P = rng.uniform([-0.04, -0.05, 0.02], [0.04, 0.05, 0.07], (K, 3))
        if K == 2:  # one magnet on each half of the board: a joint fit the data pin down
            P[:, 0] = np.abs(P[:, 0]) * (-1, 1)
        U = rng.normal(size=(K, 3))
        U /= np.linalg.norm(U, axis=1)[:, None]
        B = sum(dipole_field(lay.positions, P[k], U[k], lay.moment) for k in range(K))
        field = to_sensor_frame(B, lay.rotations) + rng.normal(0, 0.2e-6, (lay.n_sensors, 3))
        valid = np.ones(lay.n_sensors, bool)
        valid[rng.integers(0, lay.n_sensors, 2)] = False
        if t % 5 == 0:
            field[rng.integers(0, lay.n_sensors), rng.integers(0, 3)] = np.nan
        yield field, valid, P + rng.normal(0, 0.004, (K, 3)), U + rng.normal(0, 0.1, (K, 3))


def _same(a, b, cov_rtol=1e-7):
    assert a["status"][0] == b["status"][0] and a["iterations"][0] == b["iterations"][0]
    assert a["dof"][0] == b["dof"][0]
    # to rounding (relative: a magnet the data do not pin down may wander off by metres before it fails)
    np.testing.assert_allclose(a["position"], b["position"], rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(a["axis"], b["axis"], rtol=0, atol=1e-8)
    np.testing.assert_allclose(a["chi2"], b["chi2"], rtol=1e-10)
    np.testing.assert_allclose(a["residual_rms"], b["residual_rms"], rtol=1e-10)
    if a["status"][0] < 0:
        assert np.isnan(a["covariance"]).all() and np.isnan(b["covariance"]).all()
    else:
        np.testing.assert_allclose(a["covariance"], b["covariance"], rtol=cov_rtol, atol=1e-22)


@pytest.mark.parametrize("rotated", [False, True])
@pytest.mark.parametrize("xtol", [1e-3, 0.15])
def test_the_kernel_fits_as_the_numpy_path(numpy_path, rotated, xtol):
    if not framekernel.kernel_available():
        pytest.skip(f"the kernel is not in use: {framekernel.kernel_status()}")
    rng = np.random.default_rng(5)
    lay = Layout.grid(4, 5, 0.03)
    if rotated:
        lay = lay.replace(rotations=tilted_rotations(rng.normal(0, 0.3, (20, 3))))
    stop = Stopping(xtol=xtol)
    statuses = set()
    for field, valid, p0, u0 in _frames(rng, lay, 40):
        args = (lay, field, p0[0], u0[0], lay.moment, valid, stop)
        a, pa = lm_frame_parts(*args)
        b, pb = numpy_path(lm_frame_parts, *args)
        _same(a, b)
        statuses.add(int(a["status"][0]))
        for x, y in ((pa.weight, pb.weight), (pa.measured, pb.measured)):
            np.testing.assert_array_equal(x, y)
        np.testing.assert_allclose(pa.residual, pb.residual, rtol=0, atol=1e-9)
        np.testing.assert_allclose(pa.model, pb.model, rtol=1e-9, atol=1e-9)
        # the acceptance test's sums: the kernel's, and those the numpy path's arrays give
        assert pb.summary is None
        np.testing.assert_allclose(pa.summary, _frame_sums(pb), rtol=1e-8, atol=1e-12)
    assert statuses & {1, 2}  # fits that converged, by either test


def test_the_kernel_fits_two_magnets_jointly_as_the_numpy_path(numpy_path):
    if not framekernel.kernel_available():
        pytest.skip(f"the kernel is not in use: {framekernel.kernel_status()}")
    rng = np.random.default_rng(8)
    lay = Layout.grid(4, 5, 0.03)
    lay = lay.replace(magnets=tuple(MagnetSpec(lay.moment, name=n) for n in ("m1", "m2")))
    for field, valid, P0, U0 in _frames(rng, lay, 20, K=2):
        args = (lay, field, P0, U0, np.array([lay.moment, lay.moment]), valid, Stopping(xtol=0.05))
        # one of these frames loses a magnet (it wanders off to 0.4 m): its covariance, of order 1e33, agrees
        # to 2e-6 (Cholesky against LU on a matrix that ill-conditioned)
        _same(lm_frame_joint(*args), numpy_path(lm_frame_joint, *args), cov_rtol=1e-5)


def test_the_kernel_reports_what_the_numpy_path_does_for_frames_it_cannot_fit(numpy_path):
    lay = Layout.grid(2, 1, 0.03)
    too_few = (lay, np.zeros((2, 3)), np.array([0, 0, 0.03]), np.array([0, 0, 1.0]), lay.moment, np.array([1, 0], bool))
    at_a_sensor = (lay, np.ones((2, 3)) * 1e-6, lay.positions[0].copy(), np.array([0, 0, 1.0]), lay.moment, None)
    for args, code in ((too_few, -2), (at_a_sensor, -3)):
        a, _ = lm_frame_parts(*args)
        b, _ = numpy_path(lm_frame_parts, *args)
        assert a["status"][0] == b["status"][0] == code
        assert a["iterations"][0] == b["iterations"][0] == 0
        assert np.isnan(a["covariance"]).all()


def test_the_kernel_can_be_switched_off_and_says_why(monkeypatch):
    monkeypatch.setenv(framekernel.KERNEL_ENV, "numpy")
    framekernel.reset_kernel()
    try:
        assert not framekernel.kernel_available()
        assert framekernel.kernel_status() == "numpy (the compiled kernel is switched off by MAGLOC_KERNEL=numpy)"
        monkeypatch.setenv(framekernel.KERNEL_ENV, "fast")
        framekernel.reset_kernel()
        assert framekernel.kernel_status() == "numpy (MAGLOC_KERNEL='fast' is neither auto nor numpy)"
        out = subprocess.run(
            [sys.executable, "-m", "magloc", "--version"], capture_output=True, text=True, check=True
        ).stdout
        assert "fit kernel: numpy (MAGLOC_KERNEL='fast' is neither auto nor numpy)" in out
    finally:
        monkeypatch.delenv(framekernel.KERNEL_ENV)
        framekernel.reset_kernel()


def test_a_stale_or_missing_library_is_named(tmp_path, monkeypatch):
    if not _compiler():
        pytest.skip("no C compiler here to build a library of another ABI")
    src = tmp_path / "_framefit.c"
    src.write_text("int magloc_framefit_abi(void) { return 999; }\n")
    lib = tmp_path / framekernel.KERNEL_LIB
    subprocess.run(["cc", "-shared", "-fPIC", "-o", str(lib), str(src)], check=True)
    monkeypatch.setattr(framekernel, "__file__", str(tmp_path / "lm_frame.py"))
    framekernel.reset_kernel()
    try:
        assert framekernel.kernel_status() == (
            f"numpy ({lib.name} is stale (ABI 999, this magloc needs {framekernel.KERNEL_ABI}: rebuild it with `make`))"
        )
        lib.unlink()
        framekernel.reset_kernel()
        assert "missing" in framekernel.kernel_status() and not framekernel.kernel_available()
    finally:
        framekernel.reset_kernel()
