"""Simulation: build a batched system from specs, integrate it, collect a Result."""
