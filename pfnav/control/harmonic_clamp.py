"""The clamp of vector_potential eq 7, as its own term: what the extra Dirichlet value V2n = -1 on the
trapping part of Gamma' (= {V1n = C/2}) adds to the PPC.

With the clamp, the PPC magnitude is alpha_1 V2n_c, V2n_c the harmonic function equal to 1 on Gamma, 0 on
Gamma_delta and -1 on Gamma'_o (``pfnav.fields.flowlines.strength_field``). This term is the difference
a0 (V2n_c - V2n) Q_n, V2n = V1n / C, a0 = alpha_1'' the PPC's static gain, so ``harmonic_ppc`` +
``harmonic_clamp`` = (a0 V2n_c + a1 |q'_n| V2n) Q_n and a config switches the clamp off by dropping one term.
The clamp value is applied to the static part of alpha_1 only: multiplying the speed part a1 |q'_n| by
V2n_c < 0 would make the clamp pull an approaching robot harder INTO the obstacle the faster it comes
(tried: with a1 > 0 and no normal damping the gripper went through the rectangle). Give it the PPC's a0.
Between Gamma' and Gamma_delta over Gamma_o the sum points INTO the obstacle: the robot is held (clamped)
in the inner half of the band, where the LAC acts. Zero outside the band and, to within the discretisation,
away from the trapping piece.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import NonNegativeFloat

from pfnav.control.band import BandTermSpec, band_context
from pfnav.control.base import Term, World
from pfnav.registry import register


@register("term", "harmonic_clamp")
class HarmonicClampSpec(BandTermSpec):
    """Clamp a0 (V2n_clamped - V2n) Q_n: the eq-7 Dirichlet value -1 on Gamma'_o, as a separate term."""

    type: Literal["harmonic_clamp"] = "harmonic_clamp"
    a0: NonNegativeFloat = 1.0  # the PPC's alpha_1'' (use the same value)

    batch_fields = ("a0",)

    def build(self, batch=None, world: World | None = None) -> HarmonicClamp:
        context = band_context(self.band, world, needs="strength")
        return HarmonicClamp(self.label, context, self.stacked(batch, "a0"))


class HarmonicClamp(Term):
    def __init__(self, name, context, a0):
        self.name, self.context, self.a0 = name, context, a0

    def __call__(self, t, state):
        position = self.context.plant.task_position(state)
        v2n, qn, inside = self.context.normal(position)
        v2n_clamped, _, _ = self.context.fields.strength.evaluate(position)
        difference = np.where(inside, v2n_clamped - v2n, 0.0)
        force = (self.a0 * difference)[:, None] * qn
        return self.context.to_generalized(state, force)
