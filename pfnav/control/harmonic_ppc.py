"""Harmonic penetration-prevention control (PPC) of vector_potential, eqs 4, 6 and 7.

u_1n = M_n Q_n with Q_n the unit normal field of eq 6 (V1n harmonic in the band A_delta, C on Gamma,
0 on Gamma_delta; here oriented OUT of the obstacle, -grad V1n/|grad V1n|) and the magnitude of eq 7,
M_n = alpha_1(q, q') V2n(q), where V2n (1 on Gamma, 0 on Gamma_delta) is V1n / C. alpha_1 is eq 4's
alpha_1'' + alpha_1'(q'_n) = a0 + dominate |Q_n^T f_g(q)| + a1 |q'_n| (see :func:`pfnav.control.band.alpha_1`),
q'_n = Q_n^T q', f_g u_g's stiffness force (the band's ``u_g`` model): the static part is sized from the
normal component of the dynamics it must hold, as eq 11 sizes the velocity PPC's alpha_2 from
|e_n^T f| ("u_1 is dependent on u_g", eq 3). With ``dominate = 1`` the rest point of PPC + u_g on a face
where u_g pushes with p lies at V2n = p / (a0 + p) < 1 (no static penetration whatever the target), inside
Gamma' where p > a0.
``static_profile: barrier`` reads eq 7's magnitude as alpha_1 V2n / (1 + b - V2n) (b = ``barrier``): weak
far from the face, alpha_1 / b at it (a reading tried for Fig 10, issue 19; ex2_no_clamp.yaml).
Zero outside the band. The clamp (the extra Dirichlet value V2n = -1 on Gamma'_o) is the separate term
``harmonic_clamp``.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import NonNegativeFloat, PositiveFloat

from pfnav.arrays import namespace
from pfnav.control.band import BandTermSpec, alpha_1, band_context
from pfnav.control.base import Term, World
from pfnav.registry import register


@register("term", "harmonic_ppc")
class HarmonicPPCSpec(BandTermSpec):
    """Harmonic PPC alpha_1 V2n Q_n along the eq-6 normal field, alpha_1 = a0 + a1|q'_n| (eqs 4, 6, 7)."""

    type: Literal["harmonic_ppc"] = "harmonic_ppc"
    a0: NonNegativeFloat = 1.0  # alpha_1'': static strength at Gamma [N]
    a1: NonNegativeFloat = 0.0  # alpha_1' = a1 |q'_n| [N s/m]
    dominate: NonNegativeFloat = 0.0  # times |Q_n . f_g| added to alpha_1'' (needs band.u_g)
    # eq 7's magnitude profile (a reading: eq 7 is garbled): "linear" alpha_1 V2n; "barrier" alpha_1 V2n /
    # (1 + barrier - V2n), weak far out and growing as the face nears (issue 19's barrier-shaped PPC)
    static_profile: Literal["linear", "barrier"] = "linear"
    barrier: PositiveFloat = 0.1  # barrier profile: its value at the face is alpha_1 / barrier

    batch_fields = ("a0", "a1", "dominate")
    ablations = {**BandTermSpec.ablations,
                 "no_static_gain": "eq 4's alpha_1'' = a0 set to 0 (only the speed term a1 |q'_n| is left)",
                 "no_speed_gain": "eq 4's alpha_1'(q'_n) = a1 |q'_n| set to 0 (only the static a0 is left)",
                 "flat_strength": "eq 7's V2n factor replaced by 1 over the band (a step at Gamma_delta)",
                 "reversed": "the PPC along -Q_n (eq 6's normal field flipped: pushes into the obstacle)"}

    def build(self, batch=None, world: World | None = None) -> HarmonicPPC:
        context = band_context(self.effective_band(), world, needs="dominance" if self.dominate > 0 else "")
        a0, a1 = self.stacked(batch, "a0"), self.stacked(batch, "a1")
        return HarmonicPPC(self.label, context, 0.0 * a0 if self.ablated("no_static_gain") else a0,
                           0.0 * a1 if self.ablated("no_speed_gain") else a1, self.stacked(batch, "dominate"),
                           flat=self.ablated("flat_strength"), sign=-1.0 if self.ablated("reversed") else 1.0,
                           barrier=self.barrier if self.static_profile == "barrier" else None)


def static_gain(context, a0, dominate, state, qn, dominates: bool | None = None):
    """alpha_1'' = a0 + dominate |Q_n . f_g| (the PPC's and the clamp's static gain). ``dominates`` (whether
    any dominate > 0, decided at build time so that the compiled engine need not look at array values)
    defaults to that test on ``dominate``."""
    if dominates is None:
        dominates = bool(np.any(np.asarray(dominate) > 0))
    if not dominates:
        return a0
    xp = namespace(state, qn)
    return a0 + dominate * xp.abs(xp.sum(qn * context.goal_force(state), axis=1))


class HarmonicPPC(Term):
    def __init__(self, name, context, a0, a1, dominate, flat=False, sign=1.0, barrier=None):
        self.name, self.context, self.a0, self.a1, self.dominate = name, context, a0, a1, dominate
        self.flat, self.sign = flat, sign  # ablations (HarmonicPPCSpec.ablations)
        self.barrier = barrier  # None: the linear profile
        self.dominates = bool(np.any(np.asarray(dominate) > 0))  # static: u_g's force is needed

    def __call__(self, t, state):
        xp = namespace(state)
        position, velocity = self.context.kinematics(state)
        v2n, qn, inside = self.context.normal(position)
        if self.flat:
            v2n = xp.where(inside, 1.0, 0.0)
        elif self.barrier is not None:
            v2n = v2n / (1.0 + self.barrier - v2n)
        normal_speed = xp.sum(velocity * qn, axis=1)
        a0 = static_gain(self.context, self.a0, self.dominate, state, qn, self.dominates)
        force = (self.sign * alpha_1(a0, self.a1, normal_speed) * v2n)[:, None] * qn
        return self.context.to_generalized(state, force)
