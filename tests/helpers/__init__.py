"""Helpers the tests share (synthetic data, builders); tests/conftest.py puts tests/ on sys.path."""
