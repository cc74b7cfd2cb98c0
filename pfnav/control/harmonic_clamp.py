"""The clamp of vector_potential eq 7, as its own term: what the extra Dirichlet value V2n = -1 on the
trapping part of Gamma' (= {V1n = C/2}) adds to the PPC.

With the clamp, the PPC magnitude is alpha_1 V2n_c, V2n_c harmonic, 1 on Gamma, 0 on Gamma_delta and -1 on
Gamma'_o. Over a trapping part that runs the whole way round, V2n_c is a function of V1n alone, and a
harmonic function of V1n is affine in it: with v = V1n / C, V2n_c = 4 v - 3 between Gamma and Gamma'
(v >= 1/2) and -2 v beyond (exact). Here that profile is applied over Gamma_o through the band's clamp
weight w (1 on Gamma_o, 0 on Gamma_T, ramped over a few cm of arc at the ends; given by ``clamp_ends`` or
derived from u_g per sweep point, :mod:`pfnav.control.partition`) instead of a harmonic solve per target
(``pfnav.fields.flowlines.strength_field`` solves it for given ends; the two agree away from the ends).
This term is the difference a0 w (V2n_c - V2n) Q_n, V2n = V1n / C, a0 = alpha_1'' the PPC's static gain,
so ``harmonic_ppc`` +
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

from pfnav.arrays import namespace
from pfnav.control.band import BandTermSpec, band_context
from pfnav.control.base import Term, World
from pfnav.control.harmonic_ppc import static_gain
from pfnav.registry import register


@register("term", "harmonic_clamp")
class HarmonicClampSpec(BandTermSpec):
    """Clamp a0 (V2n_clamped - V2n) Q_n: the eq-7 Dirichlet value -1 on Gamma'_o, as a separate term."""

    type: Literal["harmonic_clamp"] = "harmonic_clamp"
    a0: NonNegativeFloat = 1.0  # the PPC's alpha_1'' (use the same value)
    dominate: NonNegativeFloat = 0.0  # as the PPC's: alpha_1'' = a0 + dominate |Q_n . f_g|

    batch_fields = ("a0", "dominate")
    ablations = {**BandTermSpec.ablations,
                 "reversed": "the clamp's difference with its sign flipped (eq 7's V2n = -1 on Gamma'_o read as +1: "
                             "pushes out beyond Gamma' instead of holding the robot inside)",
                 "everywhere": "the clamp all round the obstacle (Gamma'_o = all of Gamma', the partition ignored)"}

    def build(self, batch=None, world: World | None = None) -> HarmonicClamp:
        context = band_context(self.effective_band(), world, needs="strength")
        return HarmonicClamp(self.label, context, self.stacked(batch, "a0"), self.stacked(batch, "dominate"),
                             sign=-1.0 if self.ablated("reversed") else 1.0, everywhere=self.ablated("everywhere"))


def clamped_strength(v2n: np.ndarray) -> np.ndarray:
    """V2n_c for a clamp all the way round: 1 on Gamma, -1 on Gamma' (v = 1/2), 0 on Gamma_delta, affine in
    v = V1n / C on each side of Gamma' (so harmonic)."""
    return namespace(v2n).where(v2n >= 0.5, 4.0 * v2n - 3.0, -2.0 * v2n)


class HarmonicClamp(Term):
    def __init__(self, name, context, a0, dominate, sign=1.0, everywhere=False):
        self.name, self.context, self.a0, self.dominate = name, context, a0, dominate
        self.sign, self.everywhere = sign, everywhere  # ablations (HarmonicClampSpec.ablations)
        self.dominates = bool(np.any(np.asarray(dominate) > 0))  # static: u_g's force is needed

    def __call__(self, t, state):
        xp = namespace(state)
        position = self.context.plant.task_position(state)
        v2n, qn, inside = self.context.normal(position)
        weight = 1.0 if self.everywhere else self.context.clamp_weight(position)
        difference = xp.where(inside, clamped_strength(v2n) - v2n, 0.0) * weight
        gain = static_gain(self.context, self.a0, self.dominate, state, qn, self.dominates)
        force = (self.sign * gain * difference)[:, None] * qn
        return self.context.to_generalized(state, force)
