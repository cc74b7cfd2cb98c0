"""NLAD heading and path-velocity dynamics from a sensor ring (attractor_dynamics eqs 18-24).

Heading (eq 23 without f_stoch, which is the separate ``heading_noise`` term):
    phi' = -lambda_t sin(phi - psi_t) + sum_i lambda_i (phi - psi_i) exp(-(phi - psi_i)^2 / (2 sigma_i^2))
with psi_t the target direction seen from the robot, psi_i = phi + theta_i the sensor directions, lambda_i
(eq 19) and sigma_i (eq 20) from the readings d_i of :func:`pfnav.heading.sensors.cone_readings`.

Path velocity (eq 24): v' = -c1 (v - V_tar) - c2 (v - V_obs). The paper leaves V_tar, V_obs and how c1, c2
are "adjusted" open; here (after Bicho 2000) each desired speed keeps the rate at which its fixed point
shifts, ~ v / distance, below psi_dot_max: V_tar = min(psi_dot_max d_target, v_max), V_obs =
min(psi_dot_max d_min, v_max) with d_min the closest reading; the weights follow the obstacle strength
w = exp(-d_min / beta2) = max_i lambda_i / beta1: c1 (1 - w) and c2 w, so the obstacle term dominates
close to obstacles and the target term in free space. Eq 25 is checked on (lambda_t, beta1, c1, c2).
"""

from __future__ import annotations

from dataclasses import replace
from typing import ClassVar, Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat

from pfnav.arrays import namespace
from pfnav.control.base import Term, TermSpec, World
from pfnav.heading.fields import nlad_terms
from pfnav.heading.sensors import SensorRingSpec, cone_readings
from pfnav.registry import register

BETA1_PAPER = float(np.exp(3.25))  # 1/s, puts the pitchfork at 0.65 m (pfnav/heading/PARAMETERS.md)


def _heading_robot():
    from pfnav.plants.heading_robot import HeadingRobotSpec

    return HeadingRobotSpec()


def target_direction(plant, state: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """psi_t: direction of the goal seen from the robot (world frame), (B,)."""
    offset = goal - plant.task_position(state)
    return namespace(offset).arctan2(offset[:, 1], offset[:, 0])


@register("term", "nlad_heading")
class NLADHeadingSpec(TermSpec):
    """NLAD heading rate f_tar + f_obs from distance sensors (attractor_dynamics eqs 18-23)."""

    type: Literal["nlad_heading"] = "nlad_heading"
    # gains may be zero or (lambda_t) negative: a broken configuration runs and fails its claims
    lambda_t: float = Field(1.0, description="1/s, target attraction (eq 22)")
    beta1: NonNegativeFloat = Field(BETA1_PAPER, description="1/s, maximal repulsion (eq 19)")
    beta2: PositiveFloat = Field(0.2, description="m, decay length of the repulsion (eq 19)")
    periodic: Literal["images", "principal"] = "images"
    sensors: SensorRingSpec = SensorRingSpec()

    batch_fields = ("lambda_t", "beta1", "beta2")
    ablations: ClassVar[dict[str, str]] = {
        "sigma_without_robot_term": "eq 20 without R/(R + d_i): sigma_i = dtheta/2 (no widening near obstacles)",
        "no_distance_decay": "eq 19 without exp(-d_i/beta2): lambda_i = beta1 for every obstacle a sensor sees",
        "obstacle_sign": "eq 18 with its sign flipped: the virtual obstacles attract the heading",
        "target_sign": "eq 22 with its sign flipped: +lambda_t sin(phi - psi_t), the target repels",
        "target_direction_relative": "angle convention: psi_t of eq 22 in the robot frame (psi_t - phi) instead of "
                                     "the external referential the paper states",
    }

    @classmethod
    def example_plant(cls):
        return _heading_robot()

    def law_params(self, beta1, beta2, lambda_t):
        """NLADParams of eqs 18-22 with this spec's sensors and ablations (term and Fig-7 analysis alike)."""
        params = self.sensors.nlad_params(beta1, beta2, -lambda_t if self.ablated("target_sign") else lambda_t,
                                          self.periodic)
        return replace(params, sigma_robot_term=not self.ablated("sigma_without_robot_term"),
                       distance_decay=not self.ablated("no_distance_decay"),
                       obstacle_sign=-1.0 if self.ablated("obstacle_sign") else 1.0)

    def build(self, batch=None, world: World | None = None) -> NLADHeading:
        lam, b1, b2 = (self.stacked(batch, f) for f in ("lambda_t", "beta1", "beta2"))
        return NLADHeading(self, lam, b1, b2, world)


class NLADHeading(Term):
    def __init__(self, spec: NLADHeadingSpec, lambda_t, beta1, beta2, world: World):
        self.name, self.sensors = spec.label, spec.sensors
        self.plant, self.goal, self.obstacles = world.plant, world.goal, world.obstacles
        # (B,) target gain pairs with phi (B,); (B, 1) obstacle gains pair with the sensor axis (B, n)
        self.params = spec.law_params(beta1[:, None], beta2[:, None], lambda_t)
        self.relative_target = spec.ablated("target_direction_relative")

    def readings(self, t: float, state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Virtual obstacles (psi_i, d_i), each (B, n)."""
        return cone_readings(self.plant.task_position(state), self.plant.heading(state), self.obstacles, t,
                             self.sensors)

    def __call__(self, t, state):
        psi_i, d_i = self.readings(t, state)
        psi_t = target_direction(self.plant, state, self.goal)
        if self.relative_target:
            psi_t = psi_t - self.plant.heading(state)
        rate = nlad_terms(self.plant.heading(state), psi_t, psi_i, d_i, self.params).total
        xp = namespace(rate)
        return xp.stack([rate, xp.zeros_like(rate)], axis=1)


@register("term", "nlad_velocity")
class NLADVelocitySpec(TermSpec):
    """NLAD path-velocity dynamics -c1 (v - V_tar) - c2 (v - V_obs) (attractor_dynamics eq 24)."""

    type: Literal["nlad_velocity"] = "nlad_velocity"
    c1: NonNegativeFloat = Field(10.0, description="1/s, target-speed relaxation rate (eq 24)")
    c2: NonNegativeFloat = Field(260.0, description="1/s, obstacle-speed relaxation rate at contact (eq 24)")
    psi_dot_max: NonNegativeFloat = Field(0.5, description="rad/s, maximal shift rate of the fixed points")
    v_max: PositiveFloat = Field(0.3, description="m/s, speed limit")
    beta2: PositiveFloat = Field(0.2, description="m, obstacle weight decay (as eq 19)")
    sensors: SensorRingSpec = SensorRingSpec()

    batch_fields = ("c1", "c2", "psi_dot_max", "v_max", "beta2")
    ablations: ClassVar[dict[str, str]] = {
        "no_obstacle_term": "eq 24 without its obstacle term -c2 (v - V_obs): the speed ignores the obstacles",
        "obstacle_term_sign": "eq 24's obstacle term with its sign flipped: +c2 (v - V_obs) repels v from V_obs",
        "no_target_term": "eq 24 without its target term -c1 (v - V_tar)",
    }

    @classmethod
    def example_plant(cls):
        return _heading_robot()

    def build(self, batch=None, world: World | None = None) -> NLADVelocity:
        values = {f: self.stacked(batch, f) for f in self.batch_fields}
        return NLADVelocity(self, values, world)


class NLADVelocity(Term):
    def __init__(self, spec: NLADVelocitySpec, values: dict, world: World):
        self.name, self.sensors = spec.label, spec.sensors
        self.plant, self.goal, self.obstacles = world.plant, world.goal, world.obstacles
        self.c1, self.c2, self.psi_dot_max = values["c1"], values["c2"], values["psi_dot_max"]
        self.v_max, self.beta2 = values["v_max"], values["beta2"]
        self.obstacle_sign = 0.0 if spec.ablated("no_obstacle_term") else -1.0 if spec.ablated("obstacle_term_sign") \
            else 1.0
        self.target_sign = 0.0 if spec.ablated("no_target_term") else 1.0

    def readings(self, t: float, state: np.ndarray) -> np.ndarray:
        """Sensor readings d_i (B, n), m (inf: nothing seen)."""
        return cone_readings(self.plant.task_position(state), self.plant.heading(state), self.obstacles, t,
                             self.sensors)[1]

    def desired(self, t: float, state: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(V_tar, V_obs, w), each (B,)."""
        position = self.plant.task_position(state)
        d_i = self.readings(t, state)
        xp = namespace(d_i, position)
        d_min = xp.min(d_i, axis=1) if d_i.shape[1] else xp.full(state.shape[0], xp.inf)
        d_target = xp.linalg.norm(self.goal - position, axis=1)
        v_tar = xp.minimum(self.psi_dot_max * d_target, self.v_max)
        v_obs = xp.minimum(self.psi_dot_max * d_min, self.v_max)
        return v_tar, v_obs, xp.exp(-d_min / self.beta2)

    def __call__(self, t, state):
        v = self.plant.speed(state)
        v_tar, v_obs, w = self.desired(t, state)
        rate = (-self.target_sign * self.c1 * (1 - w) * (v - v_tar)
                - self.obstacle_sign * self.c2 * w * (v - v_obs))
        xp = namespace(rate)
        return xp.stack([xp.zeros_like(rate), rate], axis=1)
