"""The fit: a magnet's field, the unknowns, Levenberg-Marquardt, the cold start, acceptance, the bound.

Modules, each one concept (shapes and units in their docstrings; SI):

=================  ======================================================================
``dipole``         the point dipole's field and Jacobian, the sensor frames
``magnet_models``  finite magnets (cylinder, cuboid) and every model's field and pose Jacobian
``sphere``         the unit sphere of the axis: tangent basis and exponential map
``unknowns``       the parameter vector (pose, moment, background) and the forward model
``superposition``  K magnets' summed field and its Jacobian
``lm``             the batched Levenberg-Marquardt core
``lm_frame``       one frame's Levenberg-Marquardt in plain floats, or compiled (one magnet or K)
``solver``         fits of a batch of frames: warm-started LM, the cold-started fit, the result
``coldstart``      the grid search with the moment solved linearly
``joint``          K magnets fitted jointly, their cold start and acceptance
``acceptance``     when a finished fit counts as a pose
``crlb``           the Cramér-Rao bound; whether a layout can determine a pose at all
``metrics``        the paper's error measures
=================  ======================================================================
"""

from magloc._lazy import exports

_EXPORTS = {
    "MagnetSpec": "magnet_models",
    "magnet_field": "magnet_models",
    "Unknowns": "unknowns",
    "predict": "unknowns",
    "Solution": "solver",
    "FrameResult": "solver",
    "TERMINATION_MESSAGES": "solver",
    "levenberg_marquardt": "solver",
    "cold_solve": "solver",
    "ColdStart": "coldstart",
    "JointSolution": "joint",
    "solve_joint": "joint",
    "accept": "acceptance",
    "classify": "acceptance",
    "Bound": "crlb",
    "crlb": "crlb",
    "worst_case_crlb": "crlb",
    "check_layout": "crlb",
    "load_solvable_layout": "crlb",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
