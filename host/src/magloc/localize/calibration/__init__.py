"""Calibration against a reference (an optical tracker, a robot, a jig) from frames with known poses.

=============  =========================================================================
``result``     the :class:`Calibration`, fitting it, applying it, its file (CAL.toml)
``terms``      the measurement model of every term, its Jacobian, the robust fit
``normal``     the normal equations by blocks (the per-frame background eliminated)
``start``      starting values from the data alone: offsets, then the registration
``crossval``   ``--fit auto``: the term sets scored on held-out folds
``reference``  the reference's frame: registration, the tracked tool, rotations
``background`` a still recording's mean field per sensor (BG.toml)
``threads``    one BLAS thread for the fit
=============  =========================================================================
"""

from magloc._lazy import exports

_EXPORTS = {
    "Calibration": "result",
    "fit_calibration": "result",
    "apply_calibration": "result",
    "load_calibration": "result",
    "dump_calibration": "result",
    "user_frame": "result",
    "TERMS": "terms",
    "Known": "terms",
    "fit_terms": "terms",
    "cross_validate": "crossval",
    "ToolFrame": "reference",
    "Background": "background",
    "load_background": "background",
    "mean_background": "background",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
