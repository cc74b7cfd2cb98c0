"""Harmonic local-alignment control (LAC) of vector_potential, eqs 5, 8 and 9.

u_1t = M_t Q_t with Q_t the unit vector of eq 8's V1t (harmonic in the band cut by the flow lines rho_n
(through xi_n in Gamma_o) and rho_r (through xi_r in Gamma_T)): tangent to the obstacle, flowing from
xi_n toward xi_r, each piece of the band its own way round. Q_t is Q_n (eq 6, solved) turned by +-90 deg,
the sign per boundary sample from the band's partition (:mod:`pfnav.control.band`; why this is eq 8's
field: :mod:`pfnav.fields.boundary`). Magnitude eq 9, M_t = alpha_2(q) V2t with

    alpha_2(q) = gain + dominate * max(0, -Q_t . f_g(q)) + u_g_scale * |f_g(q)|,

f_g u_g's stiffness force at q (the band's ``u_g`` model): with ``dominate = 1`` the LAC cancels the part
of u_g that pulls back along the face and drives with ``gain`` on top ("u_1 is dependent on u_g", eq 3;
eq 5's alpha_2(q) is a function of q, and eq 11 sizes the velocity PPC's gain the same way, from the
sup of the opposing dynamics); ``dominate = 0`` is the constant gain; ``u_g_scale`` scales it with
u_g's whole stiffness force (a reading tried for Fig 10, issue 19). Two readings of V2t (eq 9 is
garbled; the profile is a config choice):

* ``eq9``: V2t = 1 on Gamma and on Gamma' = {V1n = C/2}, 0 on Gamma_delta, i.e. min(1, 2 V1n / C);
* ``inner``: the Example-2 text, "an LAC is added between Gamma and Gamma' with a strength that is set to
  zero at Gamma'": V2t = clip(2 V1n / C - 1, 0, 1), 1 on Gamma, 0 on and beyond Gamma'.
* ``plateau``: both at once: V2t = 1 between Gamma and Gamma' (eq 9's Dirichlet data, 1 on Gamma and on
  Gamma') except for a ramp to zero AT Gamma' (the text) over the outer ``ramp`` fraction of the V1n
  interval [C/2, C]: V2t = clip((V1n / C - 1/2) / (ramp / 2), 0, 1). With ``inner`` the strength is
  already small where the clamp holds a robot that u_g pulls outward (V1n ~ 0.65 C: 30 %), and the LAC
  stalls there; the plateau keeps it at full strength inside Gamma'.

Zero outside the band.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat

from pfnav.arrays import namespace
from pfnav.control.band import BandTermSpec, band_context
from pfnav.control.base import Term, World
from pfnav.fields.harmonic import lac_strength
from pfnav.registry import register


@register("term", "harmonic_lac")
class HarmonicLACSpec(BandTermSpec):
    """Harmonic LAC alpha_2 V2t Q_t along the eq-8 tangent field (eqs 8, 9)."""

    type: Literal["harmonic_lac"] = "harmonic_lac"
    gain: NonNegativeFloat = 1.0  # alpha_2's constant part [N]
    dominate: NonNegativeFloat = 0.0  # times u_g's adverse tangential pull added to alpha_2 (needs band.u_g)
    u_g_scale: NonNegativeFloat = 0.0  # times |f_g(q)| (u_g's stiffness force) added to alpha_2 (needs band.u_g)
    profile: Literal["eq9", "inner", "plateau"] = "eq9"
    ramp: float = Field(0.2, gt=0.0, le=1.0, description="plateau: ramp width as a fraction of [C/2, C]")

    batch_fields = ("gain", "dominate", "u_g_scale")
    ablations = {**BandTermSpec.ablations,
                 "reversed": "the LAC along -Q_t (eq 8's tangent field flipped: flows toward xi_n, away from xi_r)",
                 "no_dominance": "eq 5's alpha_2(q) without u_g's adverse pull (a constant gain, dominate = 0)",
                 "flat_strength": "eq 9's V2t replaced by 1 over the whole band (acts beyond Gamma' too)"}

    def build(self, batch=None, world: World | None = None) -> HarmonicLAC:
        dominate = self.stacked(batch, "dominate")
        if self.ablated("no_dominance"):
            dominate = 0.0 * dominate
        scale = self.stacked(batch, "u_g_scale")
        needs = "dominance" if np.any(dominate > 0) or np.any(scale > 0) else "tangent"
        context = band_context(self.effective_band(), world, needs=needs)
        return HarmonicLAC(self.label, context, self.stacked(batch, "gain"), dominate,
                           "flat" if self.ablated("flat_strength") else self.profile, self.ramp,
                           sign=-1.0 if self.ablated("reversed") else 1.0, u_g_scale=scale)


def lac_profile(v1n, C: float, profile: str, ramp: float = 0.2):
    """V2t of eq 9 under the chosen reading (see the module docstring)."""
    xp = namespace(v1n)
    if profile == "eq9":
        return lac_strength(v1n, C)
    if profile == "flat":  # the flat_strength ablation
        return xp.ones_like(xp.asarray(v1n, dtype=float))
    if profile == "plateau":
        return xp.clip((xp.asarray(v1n) / C - 0.5) / (0.5 * ramp), 0.0, 1.0)
    return xp.clip(2.0 * xp.asarray(v1n) / C - 1.0, 0.0, 1.0)


class HarmonicLAC(Term):
    def __init__(self, name, context, gain, dominate, profile, ramp, sign=1.0, u_g_scale=0.0):
        self.name, self.context, self.gain, self.dominate = name, context, gain, dominate
        self.profile, self.ramp, self.sign, self.u_g_scale = profile, ramp, sign, u_g_scale
        # static (decided at build time, not on array values under jit): alpha_2 depends on u_g's force
        self.uses_goal = bool(np.any(np.asarray(dominate) > 0) or np.any(np.asarray(u_g_scale) > 0))

    def __call__(self, t, state):
        xp = namespace(state)
        context = self.context
        position = context.plant.task_position(state)
        v1n, qn, inside = context.fields.normal.evaluate(position)
        qt = self.sign * context.tangent(position, qn)
        strength = xp.where(inside, lac_profile(v1n, context.fields.C, self.profile, self.ramp), 0.0)
        alpha_2 = self.gain
        if self.uses_goal:
            pull = context.goal_force(state)
            adverse = xp.maximum(0.0, -xp.sum(qt * pull, axis=1))
            alpha_2 = alpha_2 + self.dominate * adverse + self.u_g_scale * xp.linalg.norm(pull, axis=1)
        force = (alpha_2 * strength)[:, None] * qt
        return context.to_generalized(state, force)
