"""Control terms of the tentacle paper (eqs 16-20, 23, 29-31) for the ``tentacle_arm`` plant.

The paper's control forces are DENSITIES along the arm, F(s, t) (eqs 16-17, 29-30). On the discretised
arm the generalized force of segment k is the integral of the density over the segment: for the PD
(eq 29-30 = -dPi_att/dp - K p', eqs 18-20) that is h (-k1 e_k - k2 e_k'), the exact gradient of the
discretised Pi_att = k/2 int ((theta - theta_T)^2 + (q - q_T)^2) ds (eq 15). This keeps the gains' meaning
(and the motion) independent of N, which the convergence check in N relies on.

- ``tentacle_gravity_compensation``: + dE_pot/dp (the first terms of eqs 16-17), derived here from eq 12
  itself with the arm's NOMINAL parameters (rho, g, l and the direction of gravity), never from the plant's
  own gravity model: swapping the integrals, E_pot = rho g int_0^l int_0^s sin q ds' ds = rho g int_0^l
  (l - s') sin q(s') ds', so with q constant on segment k, dE_pot/dq_k = rho g cos q_k int_seg (l - s') ds'
  = rho g h (l - s_k) cos q_k and dE_pot/dtheta_k = 0 (for gravity along a unit g^: -rho g h (l - s_k)
  g^ . du/dp_k). A plant whose gravity or masses differ from eq 12 (its ablations) is then NOT compensated
  exactly, and test 1 misses its target.
- ``tentacle_shape_pd``: eqs 29-31, target eq 27 (theta_T = q_T = slope * s, ``target: linear``, the
  default) or eq 28 (the constant pi/4, ``target: constant``).
- ``tentacle_repulsion``: eq 23 around the obstacle POINT (xR, yR, zR), as a density along the whole arm:
  Pi_rep = int_0^l 1/2 eta (1/d(s) - 1/d0)^2 ds (d(s) <= d0), integrated with ``points_per_segment``
  midpoints per segment; each point's force -grad Pi_rep is mapped through its own Jacobian transpose.
  ``acts_on: tip`` (for comparison only) applies eq 23 at the tip alone, weighted by l.
"""

from __future__ import annotations

import math
from typing import ClassVar, Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat, PositiveInt

from pfnav.arrays import namespace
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
    """Gravity compensation + dE_pot/dp from eq 12 with the arm's nominal rho, g, l (tentacle eqs 12, 16-17)."""

    type: Literal["tentacle_gravity_compensation"] = "tentacle_gravity_compensation"
    density: PositiveFloat | None = Field(
        None, description="the compensation's model of rho [kg/m]; default: the plant's nominal density (set it "
        "to run a plant whose mass the controller does not know, test1_mass_error.yaml)")

    ablations: ClassVar[dict[str, str]] = {
        "sign": "subtracts dE_pot/dp instead of adding it (eqs 16-17's first term with the wrong sign)",
        "omitted": "no gravity compensation (eqs 16-17 without dE_pot/dp)",
    }

    @classmethod
    def example_plant(cls):
        return _arm_example()

    def build(self, batch=None, world: World | None = None) -> GravityCompensation:
        _require_arm(world.plant, self.type)
        sign = 0.0 if self.ablated("omitted") else -1.0 if self.ablated("sign") else 1.0
        return GravityCompensation(self.label, world.plant, sign, self.density)


def eq12_gradient(theta: np.ndarray, q: np.ndarray, derivative, density: float, gravity: float, length: float,
                  direction: np.ndarray) -> np.ndarray:
    """d/dp of E_pot = rho g int_0^l (l - s') (-g^ . u(s')) ds' (eq 12) for angles constant on N equal
    segments, with ``derivative(i, j)`` = d^i/dtheta^i d^j/dq^j u per segment (..., N, 3): rho g h (l - s_k)
    times -g^ . (u_10, u_01) (the gradient, i + j = 1) or their derivatives (higher i + j)."""
    n = theta.shape[-1]
    h = length / n
    lever = density * gravity * h * (length - (np.arange(n) + 0.5) * h)
    return -lever * (derivative(theta, q) @ direction)


class GravityCompensation(Term):
    def __init__(self, name, plant, sign: float = 1.0, density: float | None = None):
        from pfnav.plants.tentacle_arm import unit_derivative

        self.name, self.plant, self.sign = name, plant, sign
        self._unit = unit_derivative
        # the nominal model: eq 12 with the plant's declared parameters, not its (possibly ablated) bodies
        self._model = (plant.density if density is None else density, plant.gravity, plant.length,
                       plant.gravity_direction)

    def _gradient(self, state, i, j):
        n = self.plant.segments
        return eq12_gradient(state[:, :n], state[:, n : 2 * n], lambda th, q: self._unit(th, q, i, j), *self._model)

    def __call__(self, t, state):
        xp = namespace(state)
        return self.sign * xp.concatenate([self._gradient(state, 1, 0), self._gradient(state, 0, 1)], axis=1)

    def state_jacobian(self, t, state):
        """d(term)/d(state), (B, 2N, 4N), for the implicit solver's Jacobian: per segment the 2 x 2 block
        of the second derivatives of eq 12."""
        from pfnav.plants.tentacle_arm import _block_diagonal

        m = self.plant.n_controls
        tt, tq, qq = (self._gradient(state, i, j) for i, j in ((2, 0), (1, 1), (0, 2)))
        jac = np.zeros((len(state), m, state.shape[1]))
        jac[:, :, :m] = self.sign * _block_diagonal(tt, tq, tq, qq)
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

    ablations: ClassVar[dict[str, str]] = {
        "proportional": "drops the proportional term -k1 e (eqs 29-30; eq 18's -dPi_att/dp)",
        "derivative": "drops the derivative term -k2 e' (eqs 29-30; the damping F_T of eqs 19-20)",
        "proportional_sign": "+k1 e instead of -k1 e (eqs 29-30): pushes away from p_T",
        "derivative_sign": "+k2 e' instead of -k2 e' (eqs 29-30): negative damping",
    }

    @classmethod
    def example_plant(cls):
        return _arm_example()

    def build(self, batch=None, world: World | None = None) -> ShapePD:
        _require_arm(world.plant, self.type)

        def factor(name):  # the term's factor: 1, or 0 (dropped) or -1 (its sign flipped)
            return 0.0 if self.ablated(name) else -1.0 if self.ablated(f"{name}_sign") else 1.0

        return ShapePD(self.label, world.plant, factor("proportional") * self.stacked(batch, "k1"),
                       factor("derivative") * self.stacked(batch, "k2"), self.target_angles(world.plant))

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

    ablations: ClassVar[dict[str, str]] = {
        "sign": "attracts instead of repelling: +grad Pi_rep (eq 23's force with the wrong sign)",
        "omitted": "no repulsion (eq 36 without Pi_rep)",
        "gradient_factor": "the force eta (1/d - 1/d0) e without the 1/d^2 of eq 23's gradient",
    }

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
        sign = 0.0 if self.ablated("omitted") else -1.0 if self.ablated("sign") else 1.0
        return Repulsion(self.label, plant, np.asarray(self.point, float), self.eta, self.d0, s, sign * weight,
                         squared_distance=not self.ablated("gradient_factor"))


def repulsive_force(points: np.ndarray, obstacle: np.ndarray, eta: float, d0: float, power: int = 2) -> np.ndarray:
    """-grad of 1/2 eta (1/d - 1/d0)^2 (0 beyond d0) at ``points`` (..., 3); ``power`` = 0: without the
    gradient's 1/d^2 (ablation gradient_factor)."""
    xp = namespace(points, obstacle)
    offset = points - obstacle
    square = xp.sum(offset * offset, axis=-1, keepdims=True)
    inside = (square > 0) & (xp.sqrt(square) <= d0)  # d = 0: no direction, no force
    d = xp.sqrt(xp.where(inside, square, d0 * d0))  # d0 where unused: finite, and so are its derivatives
    return xp.where(inside, eta * (1 / d - 1 / d0) / d**power * offset / d, 0.0)


def repulsive_force_gradient(points: np.ndarray, obstacle: np.ndarray, eta: float, d0: float,
                             power: int = 2) -> np.ndarray:
    """d(repulsive_force)/d(point), (..., 3, 3): phi'(d) e e^T + phi(d)/d (Id - e e^T), with
    phi = eta (1/d - 1/d0) / d^power."""
    offset = points - obstacle
    d = np.linalg.norm(offset, axis=-1)[..., None, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        e = offset[..., :, None] / d  # (..., 3, 1)
        outer = e * np.swapaxes(e, -1, -2)
        phi = eta * (1 / d - 1 / d0) / d**power
        phi_prime = -eta * (1 / d ** (power + 2) + power * (1 / d - 1 / d0) / d ** (power + 1))
        grad = phi_prime * outer + phi / d * (np.eye(3) - outer)
        return np.where((d <= d0) & (d > 0), grad, 0.0)


class Repulsion(Term):
    def __init__(self, name, plant, obstacle, eta, d0, s, weight, squared_distance: bool = True):
        self.name, self.plant, self.obstacle, self.eta, self.d0 = name, plant, obstacle, eta, d0
        self.s, self.weight, self.power = s, weight, 2 if squared_distance else 0

    def __call__(self, t, state):
        points = self.plant.points(state, self.s)
        force = repulsive_force(points, self.obstacle, self.eta, self.d0, self.power)  # 0 beyond d0
        return self.weight * self.plant.generalized_force(state, self.s, force)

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
        force = repulsive_force(points, self.obstacle, self.eta, self.d0, self.power)  # (B, P, 3)
        gradient = repulsive_force_gradient(points, self.obstacle, self.eta, self.d0, self.power)
        point_jac = plant.point_jacobians(state, s)  # (B, P, 3, 2N)
        pulled = np.einsum("bpde,bpen->bpdn", gradient, point_jac).reshape(len(state), -1, 2 * n)
        # sum_i J^T H J (einsum, not BLAS: a threaded gemm stalls when sweep workers share the cores)
        jac[:, :, : 2 * n] = np.einsum("bpm,bpn->bmn", point_jac.reshape(len(state), -1, 2 * n), pulled)
        theta, q = plant.split(state)[:2]
        # sum_i w_k(s_i) f_i, in the angle frame of the unit vectors (world = plant.frame @ angle frame)
        w_force = np.einsum("pk,bpd->bkd", plant.weights(s), force) @ plant.frame
        jac[:, :, : 2 * n] += _block_diagonal(*(np.einsum("bkd,bkd->bk", unit_derivative(theta, q, i, j), w_force)
                                               for i, j in ((2, 0), (1, 1), (1, 1), (0, 2))))
        return self.weight * jac
