"""Fixtures for tests/localize; the helpers live in lochelpers.py."""

from lochelpers import grid_layout  # noqa: F401
