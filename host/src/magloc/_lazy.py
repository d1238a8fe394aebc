"""Lazy re-exports for the packages' ``__init__`` modules (PEP 562).

A package's curated names are resolved from their modules on first use, so importing one module of a
package (the layout importing the dipole's constants, say) does not import every other module of it,
and no package ``__init__`` closes an import cycle.
"""

from __future__ import annotations

import importlib

__all__ = ["exports"]


def exports(package: str, names: dict[str, str]):
    """``(__getattr__, __dir__)`` for ``package`` re-exporting ``names`` (public name → its module)."""

    def __getattr__(name: str):
        module = names.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        return getattr(importlib.import_module(f"{package}.{module}"), name)

    def __dir__():
        return sorted(names)

    return __getattr__, __dir__
