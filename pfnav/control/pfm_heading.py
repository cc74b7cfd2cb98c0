"""PFM heading and speed laws driven by the Khatib force at the robot (attractor_dynamics eqs 14, 15, 27).

F = F_a + F_r (eqs 6-7, any obstacle shape) at the robot's position, psi_F its direction, |F| its size:
    eq 14 (linear): phi' = -k wrap(phi - psi_F)       eq 15 (sine): phi' = -k |F| sin(phi - psi_F)
    eq 26 (polar):  phi' = -(|F| / v) sin(phi - psi_F)  (eq 15 with k = 1/v; needs v > 0)
    eq 27 (speed, the polar form of eq 9):  v' = |F| cos(phi - psi_F) - kd v
    (optionally kept v >= v_min: v' >= -(v - v_min) / brake_time; the robot brakes but does not reverse)
Eqs 26 + 27 on the heading robot are the damped point mass of eqs 9-10 written in polar coordinates.
(the paper: "proportional to the projection of the velocity vector in the direction of the negative
gradient"). With ``robot_radius`` R, d is measured from the robot's rim (the obstacle grown by R).
"""

from __future__ import annotations

from typing import ClassVar, Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat

from pfnav.arrays import namespace
from pfnav.control.base import Term, TermSpec, World
from pfnav.control.khatib import attractive_force, repulsive_force
from pfnav.heading.fields import wrap_angle
from pfnav.registry import register


class KhatibForceSpec(TermSpec):
    """Shared Khatib gains (eqs 4-7)."""

    xi: NonNegativeFloat = Field(1.0, description="1/s^2, attractive gain (eq 5)")
    eta: NonNegativeFloat = Field(0.02, description="m^3/s^2, repulsive gain (eq 4)")
    d0: PositiveFloat = Field(0.5, description="m, influence distance (eq 4)")
    robot_radius: NonNegativeFloat = Field(0.0, description="m, d of eq 4 from the robot's rim (0: a point)")
    min_distance: PositiveFloat = 1e-6

    @classmethod
    def example_plant(cls):
        from pfnav.plants.heading_robot import HeadingRobotSpec

        return HeadingRobotSpec()


class _KhatibForce(Term):
    def __init__(self, spec: KhatibForceSpec, batch, world: World):
        self.name, self.min_distance, self.robot_radius = spec.label, spec.min_distance, spec.robot_radius
        self.xi = spec.stacked(batch, "xi")[:, None]
        self.eta, self.d0 = spec.stacked(batch, "eta"), spec.stacked(batch, "d0")
        self.plant, self.goal, self.obstacles = world.plant, world.goal, world.obstacles

    def force(self, t: float, state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(|F|, psi_F), each (B,)."""
        position = self.plant.task_position(state)
        f = attractive_force(position, self.goal, self.xi)
        f = f + repulsive_force(position, self.obstacles, t, self.eta, self.d0, self.min_distance, self.robot_radius)
        xp = namespace(f)
        return xp.hypot(f[:, 0], f[:, 1]), xp.arctan2(f[:, 1], f[:, 0])


@register("term", "pfm_heading")
class PFMHeadingSpec(KhatibForceSpec):
    """PFM heading rate toward the Khatib force direction: linear, sine or polar (attractor_dynamics eqs 14, 15, 26)."""

    type: Literal["pfm_heading"] = "pfm_heading"
    law: Literal["linear", "sine", "polar"] = "linear"
    k: NonNegativeFloat = Field(1.0, description="1/s (eq 14) or s/m (eq 15)")

    batch_fields = ("xi", "eta", "d0", "k")
    ablations: ClassVar[dict[str, str]] = {
        "force_direction_arctan": "angle convention: psi_F = arctan(f2/f1) read literally (principal branch, "
                                  "loses the half-plane) instead of the force's direction atan2(f2, f1)",
        "no_force_magnitude": "eq 15 (and eq 26) without the factor |F|: -k sin(phi - psi_F)",
        "unwrapped_difference": "eq 14 with phi - psi_F not wrapped to (-pi, pi]",
    }

    def build(self, batch=None, world: World | None = None) -> PFMHeading:
        return PFMHeading(self, batch, world)


class PFMHeading(_KhatibForce):
    def __init__(self, spec: PFMHeadingSpec, batch, world: World):
        super().__init__(spec, batch, world)
        self.law, self.k = spec.law, spec.stacked(batch, "k")
        self.arctan, self.unit_magnitude = spec.ablated("force_direction_arctan"), spec.ablated("no_force_magnitude")
        self.unwrapped = spec.ablated("unwrapped_difference")

    def __call__(self, t, state):
        magnitude, psi_f = self.force(t, state)
        xp = namespace(magnitude, state)
        if self.arctan:
            psi_f = xp.arctan(xp.tan(psi_f))  # = arctan(f2/f1)
        if self.unit_magnitude:
            magnitude = xp.ones_like(magnitude)
        delta = self.plant.heading(state) - psi_f
        if self.law == "linear":
            rate = -self.k * (delta if self.unwrapped else wrap_angle(delta))
        elif self.law == "sine":
            rate = -self.k * magnitude * xp.sin(delta)
        else:  # eq 26: k = 1/v
            rate = -magnitude * xp.sin(delta) / self.plant.speed(state)
        return xp.stack([rate, xp.zeros_like(rate)], axis=1)


@register("term", "pfm_speed")
class PFMSpeedSpec(KhatibForceSpec):
    """PFM path acceleration |F| cos(phi - psi_F) - kd v (attractor_dynamics eq 27)."""

    type: Literal["pfm_speed"] = "pfm_speed"
    kd: NonNegativeFloat = Field(1.0, description="1/s, damping (eq 9)")
    min_speed: float | None = Field(None, description="m/s; keep v >= min_speed (eq 26 needs v > 0) by limiting "
                                    "the braking to (v - min_speed)/brake_time. None: eq 27 as printed (v may turn "
                                    "negative)")
    brake_time: PositiveFloat = Field(0.005, description="s, time constant of the fastest braking with min_speed "
                                      "(RK4 keeps v >= min_speed for dt < 2.78 brake_time)")

    batch_fields = ("xi", "eta", "d0", "kd")
    ablations: ClassVar[dict[str, str]] = {
        "no_damping": "eq 27 without -kd v",
        "no_projection": "eq 27 without cos(phi - psi_F): v' = |F| - kd v, the full force along any heading",
    }

    def build(self, batch=None, world: World | None = None) -> PFMSpeed:
        return PFMSpeed(self, batch, world)


class PFMSpeed(_KhatibForce):
    def __init__(self, spec: PFMSpeedSpec, batch, world: World):
        super().__init__(spec, batch, world)
        self.kd, self.min_speed, self.brake_time = spec.stacked(batch, "kd"), spec.min_speed, spec.brake_time
        self.kd = self.kd * (0.0 if spec.ablated("no_damping") else 1.0)
        self.projection = not spec.ablated("no_projection")

    def __call__(self, t, state):
        magnitude, psi_f = self.force(t, state)
        xp = namespace(magnitude, state)
        v = self.plant.speed(state)
        along = xp.cos(self.plant.heading(state) - psi_f) if self.projection else 1.0
        rate = magnitude * along - self.kd * v
        if self.min_speed is not None:
            # braking at most exponential toward min_speed: the exact solution never crosses it, and RK4's
            # map of v' = -v/tau stays positive for dt/tau < 2.78; with tau = 5 ms the limit only acts
            # within a few mm/s of min_speed (340 m/s^2 at 1.7 m/s), so eq 27 is otherwise unchanged
            rate = xp.maximum(rate, -(v - self.min_speed) / self.brake_time)
        return xp.stack([xp.zeros_like(rate), rate], axis=1)
