"""Damping along the flow lines of the normal field (vector_potential section V, used in Example 2):

    u_d = -V(q) (q'^T Q(q)) Q(q),   Q = Q_n of eq 6,   V(q) = b V2n(q) = b V1n(q) / C.

V is "a positive scalar field that controls the strength of the damping"; the paper does not give it. We
take it proportional to V2n so that it is b on Gamma and falls continuously to 0 on Gamma_delta (no jump
in the control where the robot enters the band). It opposes the normal component of the task velocity
only; zero outside the band. The sign of Q does not matter (Q appears twice).
"""

from __future__ import annotations

from typing import Literal

from pydantic import NonNegativeFloat

from pfnav.arrays import namespace
from pfnav.control.band import BandTermSpec, band_context
from pfnav.control.base import Term, World
from pfnav.registry import register


@register("term", "normal_damping")
class NormalDampingSpec(BandTermSpec):
    """Damping -b V2n (q'^T Q_n) Q_n of the task velocity along the eq-6 normal field (section V's u_d)."""

    type: Literal["normal_damping"] = "normal_damping"
    gain: NonNegativeFloat = 1.0  # b [N s/m]

    batch_fields = ("gain",)
    ablations = {**BandTermSpec.ablations,
                 "reversed": "u_d with its sign flipped, +V (q'^T Q) Q (feeds the normal motion instead of damping it)",
                 "flat_strength": "section V's V(q) = b over the whole band instead of b V2n (a step at Gamma_delta)"}

    def build(self, batch=None, world: World | None = None) -> NormalDamping:
        gain = self.stacked(batch, "gain")
        return NormalDamping(self.label, band_context(self.effective_band(), world),
                             -gain if self.ablated("reversed") else gain, flat=self.ablated("flat_strength"))


class NormalDamping(Term):
    def __init__(self, name, context, gain, flat=False):
        self.name, self.context, self.gain, self.flat = name, context, gain, flat

    def __call__(self, t, state):
        xp = namespace(state)
        position, velocity = self.context.kinematics(state)
        v2n, qn, inside = self.context.normal(position)
        if self.flat:
            v2n = xp.where(inside, 1.0, 0.0)
        normal_speed = xp.sum(velocity * qn, axis=1)
        force = -(self.gain * v2n * normal_speed)[:, None] * qn
        return self.context.to_generalized(state, force)
