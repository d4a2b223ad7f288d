"""Shared test helpers: running the reference and xacrokit side by side on the same input."""
