"""Test helper: the one line the engine needs for the work-energy balance on every run, applied with
monkeypatch until pfnav/sim/simulate.py passes it itself:

    stream = MetricStream(..., names, energy=energy_balance(plant, sim, t_samples, batch))
"""

from __future__ import annotations

import contextlib


@contextlib.contextmanager
def wired():
    """Within the block, every run_batch streams its plant's energy balance (pfnav.analysis.energy)."""
    import pfnav.analysis.metrics as metrics
    import pfnav.sim.simulate as simulate
    from pfnav.analysis.energy import energy_balance

    plain_stream, plain_run = metrics.MetricStream, simulate.run_batch
    current = []

    class Stream(plain_stream):
        def __init__(self, t, batch, goal, goal_tolerance, names, energy=None):
            plant, sim = current[-1]
            super().__init__(t, batch, goal, goal_tolerance, names, energy or energy_balance(plant, sim, t, batch))

    def run_batch(system, sim, keep=None):
        current.append((system.plant, sim))
        try:
            return plain_run(system, sim, keep)
        finally:
            current.pop()

    metrics.MetricStream, simulate.run_batch = Stream, run_batch
    try:
        yield
    finally:
        metrics.MetricStream, simulate.run_batch = plain_stream, plain_run
