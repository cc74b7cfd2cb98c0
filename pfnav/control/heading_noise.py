"""Stochastic heading force f_stoch of NLAD eq 23 (attractor_dynamics), seeded and batch-independent.

A piecewise-constant Gaussian signal: on [k h, (k+1) h) it equals sqrt(Q / h) n_k, n_k ~ N(0, 1), so
its integral over a hold interval has variance Q h (Q in rad^2/s, a diffusion strength: the heading of a
linear attractor of slope -a fluctuates with variance Q / (2a)). The n_k of each sweep point are drawn
up front from ``numpy.random.default_rng([seed, point_index])``: the signal depends on the seed and the
point's global index only, not on batch composition or worker count. The RK4 step whose end lands on a
hold boundary evaluates its last stage with the next value; with h >> dt that concerns dt/h of the steps.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat

from pfnav.arrays import namespace
from pfnav.control.base import Term, TermSpec, World
from pfnav.registry import register

DEFAULT_HORIZON = 10.0  # s, when the world carries no sim spec (component tests)


@register("term", "heading_noise")
class HeadingNoiseSpec(TermSpec):
    """Seeded Gaussian stochastic force on the heading rate (attractor_dynamics eq 23, f_stoch)."""

    type: Literal["heading_noise"] = "heading_noise"
    strength: NonNegativeFloat = Field(1e-3, description="Q, rad^2/s")
    hold: PositiveFloat = Field(0.05, description="s, hold time of each sample")

    batch_fields = ("strength",)

    @classmethod
    def example_plant(cls):
        from pfnav.plants.heading_robot import HeadingRobotSpec

        return HeadingRobotSpec()

    def build(self, batch=None, world: World | None = None) -> HeadingNoise:
        return HeadingNoise(self, self.stacked(batch, "strength"), world)


def noise_samples(seed: int, point_indices, n: int) -> np.ndarray:
    """(B, n) standard normal draws, row b from ``default_rng([seed, point_indices[b]])``."""
    return np.stack([np.random.default_rng([seed, int(i)]).standard_normal(n) for i in point_indices])


class HeadingNoise(Term):
    def __init__(self, spec: HeadingNoiseSpec, strength: np.ndarray, world: World):
        self.name, self.hold = spec.label, spec.hold
        horizon = world.sim.t_final if world.sim is not None else DEFAULT_HORIZON
        batch = len(world.goal)
        indices = world.point_indices if world.point_indices is not None else np.arange(batch)
        n = int(np.ceil(horizon / spec.hold)) + 2
        self.samples = np.sqrt(strength / spec.hold)[:, None] * noise_samples(world.seed, indices, n)

    def value(self, t) -> np.ndarray:
        """The held sample of each point at t, (B,); t may be a tracer (the index is computed with xp)."""
        xp = namespace(t, self.samples)
        k = xp.clip(xp.floor(t / self.hold + 1e-9), 0, self.samples.shape[1] - 1).astype(int)
        return xp.take(self.samples, k, axis=1)

    def __call__(self, t, state):
        xp = namespace(t, state, self.samples)
        rate = self.value(t)
        return xp.stack([rate, xp.zeros_like(rate)], axis=1)
