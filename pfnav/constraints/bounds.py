"""Position and velocity bounds with their penetration-prevention controls (vector_potential Example 1).

A bound keeps one task coordinate (or its velocity) on one side of a value. Its PPC lives in a band of
width ``width`` inside the admissible side and pushes back along the inward normal e_n = ``side``:

- position PPC, eq 18: u = e_n (gain / width) |q'| V_n,  V_n = 1 - margin / width  (eq 18 as intended; the
  printed ``-x/dx - 1`` is garbled: V_n must be 1 on the boundary and 0 at the band edge),
- velocity PPC, eq 19: u = e_n gain V_n,  V_n = 1 - margin / width, with gain = alpha_2 of eq 11.

Both are zero outside the band (as in eqs 18-19), so a violation is visible, not masked.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, NonNegativeFloat, PositiveFloat

from pfnav.arrays import namespace
from pfnav.constraints.base import Constraint, ConstraintSpec
from pfnav.control.base import Term, World
from pfnav.registry import register


class PPCSpec(BaseModel):
    """Penetration-prevention control of a bound: band width, gain and (position PPC) the band profile."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    width: PositiveFloat
    gain: NonNegativeFloat = 1.0
    # position PPC only: "vn" = eq 18 as intended, (gain/width)|q'| V_n; "flat" = the alternative reading
    # alpha_1 = (gain/width)|q'| alone (no V_n factor), constant across the band
    profile: Literal["vn", "flat"] = "vn"


class BoundSpec(ConstraintSpec):
    axis: int = 0
    bound: float = 0.0
    side: Literal["lower", "upper"] = "lower"
    ppc: PPCSpec | None = None

    batch_fields = ("bound", "ppc.width", "ppc.gain")

    @property
    def normal(self) -> float:
        """e_n: the direction, along the axis, in which the PPC pushes (+1 keeps q >= bound)."""
        return 1.0 if self.side == "lower" else -1.0


@register("constraint", "position_bound")
class PositionBoundSpec(BoundSpec):
    """Keep a task coordinate on one side of a value, with the position PPC of eq 18."""

    type: Literal["position_bound"] = "position_bound"
    ablations = {"reversed": "eq 18's PPC along -e_n (pushes toward the bound instead of away from it)",
                 "no_speed_factor": "eq 18's alpha_1 = (k/dx)|x'| without |x'| (a constant k/dx, in N)",
                 "no_profile": "eq 18's V_n = 1 - x/dx replaced by 1 over the band (a step at x = dx)"}

    def build(self, batch=None, world: World | None = None) -> BoundConstraint:
        return BoundConstraint(self, batch, world, velocity=False)


@register("constraint", "velocity_bound")
class VelocityBoundSpec(BoundSpec):
    """Keep a task velocity on one side of a value, with the velocity PPC of eqs 10-11 and 19."""

    type: Literal["velocity_bound"] = "velocity_bound"
    ablations = {"reversed": "eq 19's PPC along -e_n (pushes the velocity toward vc instead of away from it)",
                 "no_profile": "eq 19's V_n = 1 - (x' - vc)/dv replaced by 1 over the band (a step at vc + dv)"}

    def conflicts_with_position_ppc(self) -> bool:
        """Eq 14: the velocity PPC must point toward the origin of velocity space on its boundary,
        q'_i e_ni <= 0; otherwise it fights a position PPC at the intersection of the two bands."""
        return self.bound * self.normal > 0

    def build(self, batch=None, world: World | None = None) -> BoundConstraint:
        return BoundConstraint(self, batch, world, velocity=True)


class BoundConstraint(Constraint):
    def __init__(self, spec: BoundSpec, batch, world: World, velocity: bool):
        self.name = spec.name or ("ppc_v" if velocity else "ppc_x")
        self.plant = world.plant
        self.axis = spec.axis
        self.velocity = velocity
        self.normal = spec.normal
        self.bound = spec.stacked(batch, "bound")
        self.spec = spec
        self.batch = batch

    def coordinate(self, state):
        values = self.plant.task_velocity(state) if self.velocity else self.plant.task_position(state)
        return values[:, self.axis]

    def margin(self, state):
        offset = self.coordinate(state) - self.bound
        return offset if self.normal == 1.0 else -offset  # = normal * offset, normal = +-1, one op less

    def term(self) -> Term | None:
        if self.spec.ppc is None:
            return None
        width = self.spec.stacked(self.batch, "ppc.width")
        gain = self.spec.stacked(self.batch, "ppc.gain")
        return BoundPPC(self, width, gain)


class BoundPPC(Term):
    def __init__(self, constraint: BoundConstraint, width, gain):
        self.name = constraint.name
        self.constraint = constraint
        self.width = width
        self.gain = gain
        self.gain_per_width = gain / width  # hoisted out of the hot path (same floating-point result)
        self.sign = -1.0 if constraint.spec.ablated("reversed") else 1.0

    def __call__(self, t, state):
        c = self.constraint
        margin = c.margin(state)
        in_band = (margin >= 0.0) & (margin <= self.width)
        xp = namespace(state)
        shape = xp.where(in_band, 1.0 - margin / self.width, 0.0)
        if (not c.velocity and c.spec.ppc.profile == "flat") or c.spec.ablated("no_profile"):
            shape = xp.where(in_band, 1.0, 0.0)
        if c.velocity:
            magnitude = self.gain * shape
        else:
            speed = xp.abs(c.plant.task_velocity(state)[:, c.axis])
            if c.spec.ablated("no_speed_factor"):
                speed = xp.ones_like(speed)
            magnitude = self.gain_per_width * speed * shape
        pushed = magnitude if c.normal * self.sign == 1.0 else -magnitude  # e_n magnitude, e_n = +-1
        if len(c.plant.task_names) == 1:
            return c.plant.to_generalized(state, pushed[:, None])
        zero = xp.zeros_like(pushed)
        task_force = xp.stack([pushed if k == c.axis else zero for k in range(len(c.plant.task_names))], axis=1)
        return c.plant.to_generalized(state, task_force)
