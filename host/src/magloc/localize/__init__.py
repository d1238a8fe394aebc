"""Localization: the fit, the calibration against a reference, and tracking.

* :mod:`magloc.localize.fit`: the field of one or several magnets, the unknowns and the
  Levenberg-Marquardt fit of one frame or a batch, the cold start, the acceptance test and the
  Cramér-Rao bound. It imports neither of the two below.
* :mod:`magloc.localize.calibration`: what a real set-up gets wrong (offsets, sensor matrices, the
  registration to a reference, the tracked tool, the drift), fitted from frames with known poses.
* :mod:`magloc.localize.tracking`: frame-by-frame tracking of one or several magnets and the
  constant-velocity motion filter.
* :func:`solve` (:mod:`magloc.localize.solving`): a whole recording, batch or tracked.

SI units throughout (m, T, A·m², rad).
"""

from magloc._lazy import exports

_EXPORTS = {
    "solve": "solving",
    "Solution": "fit.solver",
    "FrameResult": "fit.solver",
    "levenberg_marquardt": "fit.solver",
    "crlb": "fit.crlb",
    "Calibration": "calibration.result",
    "fit_calibration": "calibration.result",
    "apply_calibration": "calibration.result",
    "load_calibration": "calibration.result",
    "Tracker": "tracking.tracker",
    "MultiTracker": "tracking.multi",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
