"""One BLAS thread for the calibration's dense algebra.

The calibration fit's matrices (a few hundred to a few thousand columns) are where OpenBLAS starts
its threads, and on a machine whose cores are busy those threads wait for each other: a
``magloc calibrate --fit auto`` of 324 frames × 41 sensors took 50 s with OpenBLAS's default threads
and 14 s with one, measured once on the project's shared 2-core machine (benchmarks/calibration.py
prints the time of the one-thread run). ``threadpoolctl`` (a dependency) sets the limit for a block.
"""

from __future__ import annotations

from threadpoolctl import threadpool_limits

__all__ = ["one_blas_thread"]


def one_blas_thread():
    """A context manager limiting BLAS to one thread inside it."""
    # the limit reaches the libraries loaded when it is set: numpy's BLAS and scipy's own (loaded here)
    import scipy.linalg  # noqa: F401  (scipy ships its own OpenBLAS)

    return threadpool_limits(limits=1, user_api="blas")
