"""Control terms of the tentacle paper (eqs 16-20, 23, 29-31) for the ``tentacle_arm`` plant.

The paper's control forces are DENSITIES along the arm, F(s, t) (eqs 16-17, 29-30). On the discretised
arm the generalized force of segment k is the integral of the density over the segment: for the PD
(eq 29-30 = -dPi_att/dp - K p', eqs 18-20) that is h (-k1 e_k - k2 e_k'), the exact gradient of the
discretised Pi_att = k/2 int ((theta - theta_T)^2 + (q - q_T)^2) ds (eq 15). This keeps the gains' meaning
(and the motion) independent of N, which the convergence check in N relies on.

- ``tentacle_gravity_compensation``: + dE_pot/dp (the first terms of eqs 16-17).
- ``tentacle_shape_pd``: eqs 29-31, target eq 27 (theta_T = q_T = slope * s, ``target: linear``, the
  default) or eq 28 (the constant pi/4, ``target: constant``).
- ``tentacle_repulsion``: eq 23 around the obstacle POINT (xR, yR, zR), as a density along the whole arm:
  Pi_rep = int_0^l 1/2 eta (1/d(s) - 1/d0)^2 ds (d(s) <= d0), integrated with ``points_per_segment``
  midpoints per segment; each point's force -grad Pi_rep is mapped through its own Jacobian transpose.
  ``acts_on: tip`` (for comparison only) applies eq 23 at the tip alone, weighted by l.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat, PositiveInt

from pfnav.control.base import Term, TermSpec, World
from pfnav.registry import register


def _arm_example():
    from pfnav.plants.tentacle_arm import TentacleArmSpec

    return TentacleArmSpec()


def _require_arm(plant, name: str) -> None:
    if not hasattr(plant, "point_jacobians"):
        raise ValueError(f"{name} acts on a tentacle_arm plant, not on {type(plant).__name__}")


@register("term", "tentacle_gravity_compensation")
class TentacleGravityCompensationSpec(TermSpec):
    """Gravity compensation + dE_pot/dp of the tentacle arm (tentacle eqs 16-17, first terms)."""

    type: Literal["tentacle_gravity_compensation"] = "tentacle_gravity_compensation"

    @classmethod
    def example_plant(cls):
        return _arm_example()

    def build(self, batch=None, world: World | None = None) -> GravityCompensation:
        _require_arm(world.plant, self.type)
        return GravityCompensation(self.label, world.plant)


class GravityCompensation(Term):
    def __init__(self, name, plant):
        self.name, self.plant = name, plant

    def __call__(self, t, state):
        return self.plant.gravity_torque(state)

    def state_jacobian(self, t, state):
        """d(term)/d(state), (B, 2N, 4N), for the implicit solver's Jacobian."""
        jac = np.zeros((len(state), self.plant.n_controls, state.shape[1]))
        jac[:, :, : self.plant.n_controls] = self.plant.gravity_torque_jacobian(state)
        return jac


def target_shape(kind: str, value: float, s: np.ndarray) -> np.ndarray:
    """theta_T(s) = q_T(s): ``value * s`` (eq 27, linear) or ``value`` (eq 28, constant)."""
    s = np.asarray(s, dtype=float)
    return value * s if kind == "linear" else np.full_like(s, value)


@register("term", "tentacle_shape_pd")
class TentacleShapePDSpec(TermSpec):
    """PD toward a target shape, F = -k1 (p - p_T) - k2 p' per unit length (tentacle eqs 18-20, 27-31)."""

    type: Literal["tentacle_shape_pd"] = "tentacle_shape_pd"
    k1: NonNegativeFloat = Field(12.5, description="proportional gain (eq 31) [N m / rad per m of arm]")
    k2: NonNegativeFloat = Field(1.58, description="derivative gain (eq 31) [N m s / rad per m of arm]")
    target: Literal["linear", "constant"] = Field(
        "linear", description="linear: theta_T = q_T = value * s (eq 27); constant: = value (eq 28)")
    value: float = Field(math.pi / 4, description="the slope (linear, rad/m) or the angle (constant, rad)")

    batch_fields = ("k1", "k2")

    @classmethod
    def example_plant(cls):
        return _arm_example()

    def build(self, batch=None, world: World | None = None) -> ShapePD:
        _require_arm(world.plant, self.type)
        return ShapePD(self.label, world.plant, self.stacked(batch, "k1"), self.stacked(batch, "k2"),
                       self.target_angles(world.plant))

    def target_angles(self, plant) -> np.ndarray:
        """p_T = (theta_T(s_k), q_T(s_k)) at the segment midpoints, (2N,)."""
        shape = target_shape(self.target, self.value, plant.s_mid)
        return np.concatenate([shape, shape])


class ShapePD(Term):
    def __init__(self, name, plant, k1, k2, target):
        self.name, self.plant, self.target = name, plant, target
        self.k1, self.k2 = k1[:, None] * plant.h, k2[:, None] * plant.h  # density times segment length

    def __call__(self, t, state):
        m = self.plant.n_controls
        return -self.k1 * (state[:, :m] - self.target) - self.k2 * state[:, m:]

    def state_jacobian(self, t, state):
        m = self.plant.n_controls
        eye = np.eye(m)[None]
        return np.concatenate([-self.k1[:, :, None] * eye, -self.k2[:, :, None] * eye], axis=2)


@register("term", "tentacle_repulsion")
class TentacleRepulsionSpec(TermSpec):
    """Repulsion from an obstacle point acting on every point of the arm (tentacle eq 23, 38)."""

    type: Literal["tentacle_repulsion"] = "tentacle_repulsion"
    point: tuple[float, float, float] = Field((0.3, 0.5, 0.1), description="(xR, yR, zR) [m]")
    eta: PositiveFloat = Field(1e-3, description="eta of eq 23 (per m of arm) [N m^2]")
    d0: PositiveFloat = Field(0.1, description="d0 of eq 23: the distance beyond which it vanishes [m]")
    points_per_segment: PositiveInt = Field(8, description="midpoint-rule points per segment")
    acts_on: Literal["arm", "tip"] = Field(
        "arm", description="arm: the density along the whole arm (the paper's d(p), eq 25, for every s); tip: "
        "only at the tip, with weight l (the whole arm's weight at the tip), for comparison")

    @classmethod
    def example_plant(cls):
        return _arm_example()

    def build(self, batch=None, world: World | None = None) -> Repulsion:
        _require_arm(world.plant, self.type)
        plant = world.plant
        n = self.points_per_segment
        if self.acts_on == "tip":
            s, weight = np.array([plant.length]), plant.length
        else:
            s, weight = (np.arange(plant.segments * n) + 0.5) * plant.h / n, plant.h / n
        return Repulsion(self.label, plant, np.asarray(self.point, float), self.eta, self.d0, s, weight)


def repulsive_force(points: np.ndarray, obstacle: np.ndarray, eta: float, d0: float) -> np.ndarray:
    """-grad of 1/2 eta (1/d - 1/d0)^2 (0 beyond d0) at ``points`` (..., 3)."""
    offset = points - obstacle
    d = np.linalg.norm(offset, axis=-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        magnitude = np.where(d <= d0, eta * (1 / d - 1 / d0) / d**2, 0.0)
        return np.where(d > 0, magnitude * offset / d, 0.0)


def repulsive_force_gradient(points: np.ndarray, obstacle: np.ndarray, eta: float, d0: float) -> np.ndarray:
    """d(repulsive_force)/d(point), (..., 3, 3): phi'(d) e e^T + phi(d)/d (Id - e e^T), phi = eta (1/d - 1/d0)/d^2."""
    offset = points - obstacle
    d = np.linalg.norm(offset, axis=-1)[..., None, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        e = offset[..., :, None] / d  # (..., 3, 1)
        outer = e * np.swapaxes(e, -1, -2)
        phi = eta * (1 / d - 1 / d0) / d**2
        phi_prime = -eta * (1 / d**4 + 2 * (1 / d - 1 / d0) / d**3)
        grad = phi_prime * outer + phi / d * (np.eye(3) - outer)
        return np.where((d <= d0) & (d > 0), grad, 0.0)


class Repulsion(Term):
    def __init__(self, name, plant, obstacle, eta, d0, s, weight):
        self.name, self.plant, self.obstacle, self.eta, self.d0 = name, plant, obstacle, eta, d0
        self.s, self.weight = s, weight

    def __call__(self, t, state):
        points = self.plant.points(state, self.s)
        keep = (np.linalg.norm(points - self.obstacle, axis=-1) <= self.d0).any(axis=0)  # the rest feel nothing
        force = repulsive_force(points[:, keep], self.obstacle, self.eta, self.d0)
        return self.weight * np.einsum("bpdm,bpd->bm", self.plant.point_jacobians(state, self.s[keep]), force)

    def state_jacobian(self, t, state):
        """d/dp of weight * sum_i J_i^T f_i = weight * sum_i [(dJ_i^T/dp) f_i + J_i^T (df/dr)_i J_i] (B, 2N, 4N)."""
        from pfnav.plants.tentacle_arm import _block_diagonal, unit_derivative

        plant, n = self.plant, self.plant.segments
        points = plant.points(state, self.s)
        near = np.linalg.norm(points - self.obstacle, axis=-1) <= self.d0  # (B, P): only these contribute
        jac = np.zeros((len(state), 2 * n, state.shape[1]))
        if not near.any():
            return jac
        keep = near.any(axis=0)
        s, points = self.s[keep], points[:, keep]
        force = repulsive_force(points, self.obstacle, self.eta, self.d0)  # (B, P, 3)
        gradient = repulsive_force_gradient(points, self.obstacle, self.eta, self.d0)
        point_jac = plant.point_jacobians(state, s)  # (B, P, 3, 2N)
        pulled = np.einsum("bpde,bpen->bpdn", gradient, point_jac).reshape(len(state), -1, 2 * n)
        # sum_i J^T H J (einsum, not BLAS: a threaded gemm stalls when sweep workers share the cores)
        jac[:, :, : 2 * n] = np.einsum("bpm,bpn->bmn", point_jac.reshape(len(state), -1, 2 * n), pulled)
        theta, q = plant.split(state)[:2]
        w_force = np.einsum("pk,bpd->bkd", plant.weights(s), force)  # sum_i w_k(s_i) f_i
        jac[:, :, : 2 * n] += _block_diagonal(*(np.einsum("bkd,bkd->bk", unit_derivative(theta, q, i, j), w_force)
                                               for i, j in ((2, 0), (1, 1), (1, 1), (0, 2))))
        return self.weight * jac
