"""Constraints: a boundary in position or velocity space (for metrics) and optionally its PPC term."""
