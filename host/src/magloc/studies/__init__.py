"""Studies: the paper's experiments (`paper`), Cramér-Rao layout maps (`layout_maps`), design (`design`)."""

from magloc._lazy import exports

_EXPORTS = {
    "run_paper_study": "paper",
    "run_layout_study": "layout_maps",
    "run_design_study": "design",
    "separation_map": "separation",
    "settings_table": "settings",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
