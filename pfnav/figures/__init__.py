"""Figures: registered by type, drawn from result files (never by re-simulating)."""
