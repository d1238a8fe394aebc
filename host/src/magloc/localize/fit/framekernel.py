"""The compiled one-frame fit: :mod:`magloc.localize.fit.lm_frame`'s algorithm for K point dipoles in C.

``_framefit.c`` (beside this file) runs the whitening, the dipole field and Jacobian, the damped steps,
the stopping tests and the axis retraction of one frame in one call; :func:`fit` calls it through
ctypes. At 20 sensors the numpy path spends most of a frame's fit on the cost of its numpy calls
(about 40 a trial), the kernel on the arithmetic. tests/fit/test_framekernel.py checks that both give
the same fit.

The library is built by ``make`` (tools/build_kernel.py) and by the wheel's build hook. Where it is
absent (no C compiler), stale (another ABI than this file's) or switched off with the environment
variable ``MAGLOC_KERNEL=numpy``, :func:`fit` returns None and the caller runs the numpy path:
:func:`status` says which and why (``magloc --version`` prints it).
"""

from __future__ import annotations

import ctypes
import os
import sys
from pathlib import Path

import numpy as np

__all__ = ["available", "fit", "reset", "status", "work_size"]

# must match _framefit.c (FRAMEFIT_ABI) and tools/build_kernel.py (LIB_NAME)
ABI = 1
LIB_NAME = "_framefit.dll" if sys.platform == "win32" else "_framefit.so"
ENV = "MAGLOC_KERNEL"

_state: dict = {}


def _load():
    """The library's entry point, or None with the reason kept in _state."""
    if "fn" in _state:
        return _state["fn"]
    fn, why = None, None
    choice = os.environ.get(ENV, "auto")
    path = Path(__file__).with_name(LIB_NAME)
    if choice == "numpy":
        why = f"the compiled kernel is switched off by {ENV}=numpy"
    elif choice != "auto":
        why = f"{ENV}={choice!r} is neither auto nor numpy"
    elif not path.exists():
        why = f"not built ({path.name} missing: run `make` or `python tools/build_kernel.py`)"
    else:
        try:
            lib = ctypes.CDLL(str(path))
            abi = lib.magloc_framefit_abi()
        except (OSError, AttributeError) as e:
            why = f"{path.name} did not load ({e})"
        else:
            if abi != ABI:
                why = f"{path.name} is stale (ABI {abi}, this magloc needs {ABI}: rebuild it with `make`)"
            else:
                fn = lib.magloc_framefit
                fn.restype = ctypes.c_int
                fn.argtypes = [ctypes.c_int, ctypes.c_int] + [ctypes.c_void_p] * 15
    _state["fn"], _state["why"] = fn, why
    return fn


def reset() -> None:
    """Forget the library looked up (the next fit looks again: after ``MAGLOC_KERNEL`` changed, or a
    rebuild)."""
    _state.clear()


def available() -> bool:
    """Whether :func:`fit` runs the compiled kernel."""
    return _load() is not None


def status() -> str:
    """One line: the kernel in use, or why the numpy path is."""
    return "compiled (C)" if available() else f"numpy ({_state['why']})"


def work_size(S: int, K: int) -> int:
    """Doubles of scratch the kernel needs for S sensors and K magnets (must match _framefit.c)."""
    n = 5 * K
    return 3 * S * (n + 1) + 3 * n * n + 28 * K


def _ptr(a) -> int | None:
    return None if a is None else a.__array_interface__["data"][0]


def fit(s, rot, field, valid, noise, km, opts, position, axis):
    """One frame's fit by the kernel, or None (not available, or a damped system that was not positive
    definite: the numpy path has the fallbacks for that).

    Parameters
    ----------
    s : ndarray, shape (S, 3)
        Sensor positions, m (float64, C order).
    rot : ndarray, shape (S, 3, 3) or None
        Sensor rotations (float64, C order).
    field : ndarray, shape (S, 3)
        T; a non-finite component is excluded.
    valid : ndarray of bool, shape (S,), or None
    noise : ndarray, shape (S, 3)
        σ per component, T.
    km : sequence of float, length K
        μ0 m / 4π of each dipole, T·m³.
    opts : tuple of 8 floats
        xtol, ftol, max_iter, and the damping's initial, down, up, floor, ceiling.
    position, axis : ndarray, shape (K, 3)
        Start, m and axis (normalized here).

    Returns
    -------
    dict or None
        ``p, u (K, 3), w, meas_w, r (3S,), J (3S, 5K), cov (5K, 5K) or None (JᵀJ not positive
        definite: the caller inverts it), cost, iterations, status, n_valid, rms``.
    """
    fn = _load()
    if fn is None:
        return None
    S, K = s.shape[0], len(km)
    M, n = 3 * S, 5 * K
    buf = np.empty(6 * K + 3 * M + M * n + n * n + 8 + K + 6 + work_size(S, K))
    x = buf[: 6 * K]
    x[: 3 * K] = np.asarray(position, float).reshape(-1)
    x[3 * K :] = np.asarray(axis, float).reshape(-1)
    o = 6 * K
    w, meas_w, r = buf[o : o + M], buf[o + M : o + 2 * M], buf[o + 2 * M : o + 3 * M]
    o += 3 * M
    J = buf[o : o + M * n]
    o += M * n
    cov = buf[o : o + n * n]
    o += n * n
    optv = buf[o : o + 8]
    optv[:] = opts
    kmv = buf[o + 8 : o + 8 + K]
    kmv[:] = km
    info = buf[o + 8 + K : o + 14 + K]
    work = buf[o + 14 + K :]
    f = np.ascontiguousarray(field, float)
    v = None if valid is None else np.ascontiguousarray(valid, np.uint8)
    rc = fn(
        S,
        K,
        _ptr(s),
        _ptr(rot),
        _ptr(f),
        _ptr(v),
        _ptr(noise),
        _ptr(kmv),
        _ptr(optv),
        _ptr(x),
        _ptr(w),
        _ptr(meas_w),
        _ptr(r),
        _ptr(J),
        _ptr(cov),
        _ptr(info),
        _ptr(work),
    )
    if rc != 0:
        return None
    cost, iters, st, n_valid, cov_ok, rms = info.tolist()
    return {
        "p": x[: 3 * K].reshape(K, 3),
        "u": x[3 * K :].reshape(K, 3),
        "w": w,
        "meas_w": meas_w,
        "r": r,
        "J": J.reshape(M, n),
        "cov": cov.reshape(n, n) if cov_ok else None,
        "cost": cost,
        "iterations": int(iters),
        "status": int(st),
        "n_valid": int(n_valid),
        "rms": rms,
    }
