"""Config form of the Fig-2 heading laws (PFM eq 14 / eq 15, NLAD eq 23) for the analysis kinds.

Not a registered component: analysis specs embed it as ``heading:``. Every default equals the derived
value of :mod:`pfnav.heading.parameters`; configs restate them with their reasons.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, NonNegativeFloat, PositiveFloat

from pfnav.heading.fields import (
    HeadingTerms,
    NLADParams,
    PFMFig2Params,
    check_relaxation_hierarchy,
    khatib_fig2_forces,
    nlad_fig2_field,
    nlad_fig2_terms,
    pfm_fig2_terms,
)
from pfnav.heading.sensors import SensorRingSpec


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class NLADLawSpec(_Strict):
    """NLAD gains (eqs 19, 22) and the sensor ring (eq 20)."""

    # Any sign / zero accepted: a broken configuration (target term off or reversed, no repulsion) must run
    # and fail its claims, not be rejected as bad input.
    lambda_t: float = 1.0
    beta1: NonNegativeFloat = float(np.exp(3.25))
    beta2: PositiveFloat = 0.2
    periodic: Literal["images", "principal"] = "images"
    sensors: SensorRingSpec = SensorRingSpec()
    c1: PositiveFloat | None = Field(None, description="eq 24 rates, only for the eq-25 check")
    c2: PositiveFloat | None = None

    def params(self) -> NLADParams:
        return self.sensors.nlad_params(self.beta1, self.beta2, self.lambda_t, self.periodic)

    def pitchfork_formula(self) -> float | None:
        """d* = beta2 ln(beta1 / lambda_t) (section 4.2.3, printed garbled); None if beta1/lambda_t <= 0."""
        if self.lambda_t == 0 or self.beta1 / self.lambda_t <= 0:
            return None
        return float(self.beta2 * np.log(self.beta1 / self.lambda_t))

    def hierarchy_warnings(self, factor: float = 10.0) -> list[str]:
        """Eq 25; the velocity rates are checked only when c1, c2 are given."""
        inf = float("inf")
        found = check_relaxation_hierarchy(abs(self.lambda_t), self.beta1, self.c1 or inf, self.c2 or inf, factor)
        return found


class PFMLawSpec(_Strict):
    """Khatib gains on the Fig-2 line (eqs 4-7) and the heading gain k (eqs 14, 15)."""

    xi: NonNegativeFloat = 1.0  # gains may be zero: a broken configuration runs and fails its claims
    eta: NonNegativeFloat = 0.02
    d0: PositiveFloat = 0.5
    target_gap: PositiveFloat = 0.5
    k: NonNegativeFloat = 1.0

    def params(self) -> PFMFig2Params:
        return PFMFig2Params(xi=self.xi, eta=self.eta, d0=self.d0, target_gap=self.target_gap, k=self.k)


class HeadingLawSpec(_Strict):
    """Which heading law, its parameters, and the Fig-2 obstacle (disc straight ahead, target behind it)."""

    law: Literal["pfm_linear", "pfm_sine", "nlad"]
    nlad: NLADLawSpec = NLADLawSpec()
    pfm: PFMLawSpec = PFMLawSpec()
    obstacle_radius: NonNegativeFloat = Field(0.1, description="m, NLAD only (0: a thin pole)")

    def terms(self, phi, d) -> HeadingTerms:
        """Target, obstacle and total heading rate at headings phi, distances d (batch-first)."""
        if self.law == "nlad":
            return nlad_fig2_terms(phi, d, self.nlad.params(), self.obstacle_radius,
                                   max_range=self.nlad.sensors.max_range)
        return pfm_fig2_terms(phi, d, self.pfm.params(), self.law.removeprefix("pfm_"))

    def field(self):
        """``field(phi, d) -> total`` for :func:`pfnav.analysis.fixed_points.fixed_points_on_grid`."""
        if self.law == "nlad":
            return nlad_fig2_field(self.nlad.params(), self.obstacle_radius, max_range=self.nlad.sensors.max_range)
        return lambda phi, d: self.terms(phi, d).total

    def force_direction(self, d) -> np.ndarray:
        """PFM only: psi_F, the direction of F_a + F_r at distances d."""
        fa, fr = khatib_fig2_forces(d, self.pfm.params())
        f = fa + fr
        return np.arctan2(f[..., 1], f[..., 0])

    def warnings(self) -> list[str]:
        return self.nlad.hierarchy_warnings() if self.law == "nlad" else []
