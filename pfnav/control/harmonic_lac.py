"""Harmonic local-alignment control (LAC) of vector_potential, eqs 8 and 9.

u_1t = M_t Q_t with Q_t = grad V1t / |grad V1t| from eq 8 (V1t harmonic in the band cut by the flow lines
rho_n (through xi_n in Gamma_o, V1t = 0) and rho_r (through xi_r in Gamma_T, V1t = C), Neumann on Gamma and
Gamma_delta): tangent to the obstacle, flowing from the trapping part toward xi_r, each piece of the band
its own way round. Magnitude eq 9, M_t = alpha_2 V2t with a constant alpha_2 (``gain``). Two readings of
V2t (eq 9 is garbled; the profile is a config choice):

* ``eq9``: V2t = 1 on Gamma and on Gamma' = {V1n = C/2}, 0 on Gamma_delta, i.e. min(1, 2 V1n / C);
* ``inner``: the Example-2 text, "an LAC is added between Gamma and Gamma' with a strength that is set to
  zero at Gamma'": V2t = clip(2 V1n / C - 1, 0, 1), 1 on Gamma, 0 on and beyond Gamma'.

Zero outside the band.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import NonNegativeFloat

from pfnav.control.band import BandTermSpec, band_context
from pfnav.control.base import Term, World
from pfnav.fields.harmonic import lac_strength
from pfnav.registry import register


@register("term", "harmonic_lac")
class HarmonicLACSpec(BandTermSpec):
    """Harmonic LAC alpha_2 V2t Q_t along the eq-8 tangent field (eqs 8, 9)."""

    type: Literal["harmonic_lac"] = "harmonic_lac"
    gain: NonNegativeFloat = 1.0  # alpha_2 [N]
    profile: Literal["eq9", "inner"] = "eq9"

    batch_fields = ("gain",)

    def build(self, batch=None, world: World | None = None) -> HarmonicLAC:
        context = band_context(self.band, world, needs="tangent")
        return HarmonicLAC(self.label, context, self.stacked(batch, "gain"), self.profile)


def lac_profile(v1n: np.ndarray, C: float, profile: str) -> np.ndarray:
    """V2t of eq 9 under the chosen reading (see the module docstring)."""
    if profile == "eq9":
        return lac_strength(v1n, C)
    return np.clip(2.0 * np.asarray(v1n) / C - 1.0, 0.0, 1.0)


class HarmonicLAC(Term):
    def __init__(self, name, context, gain, profile):
        self.name, self.context, self.gain, self.profile = name, context, gain, profile

    def __call__(self, t, state):
        position = self.context.plant.task_position(state)
        fields = self.context.fields
        v1n, _, inside = fields.normal.evaluate(position)
        _, qt, inside_t = fields.tangent.evaluate(position)
        strength = np.where(inside & inside_t, lac_profile(v1n, fields.C, self.profile), 0.0)
        force = (self.gain * strength)[:, None] * qt
        return self.context.to_generalized(state, force)
