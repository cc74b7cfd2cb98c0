"""Plants: robot dynamics, one module each (spec + batched implementation)."""
