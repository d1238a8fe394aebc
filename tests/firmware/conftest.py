"""Fixtures for the firmware tests; they live in fwhelpers.py (import helpers from there, never from
``conftest``, whose module name clashes with other test directories)."""

from fwhelpers import inproc, mpy32_dir, mpy_dir, vboard  # noqa: F401
