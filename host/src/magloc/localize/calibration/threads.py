"""One BLAS thread for the calibration's dense algebra.

The calibration fit's matrices (a few hundred to a few thousand columns) are where OpenBLAS starts
its threads, and on a machine whose cores are busy those threads wait for each other, which made a
whole ``--fit auto`` several times slower (docs/benchmarks.md gives the measurement). One thread is
never slower here: the work is many medium-sized products, not one large one. ``threadpoolctl`` (a
dependency) sets the limit for a block.
"""

from __future__ import annotations

from threadpoolctl import threadpool_limits

__all__ = ["one_blas_thread"]


def one_blas_thread():
    """A context manager limiting BLAS to one thread inside it."""
    # the limit reaches the libraries loaded when it is set: numpy's BLAS and scipy's own (loaded here)
    import scipy.linalg  # noqa: F401  (scipy ships its own OpenBLAS)

    return threadpool_limits(limits=1, user_api="blas")
