"""A 3-D hyper-redundant (tentacle) arm of N straight segments (tentacle paper, eqs 11-12, 24-25).

Kinematics (eqs 24-25). The arm is parametrised by its arc length s in [0, l] and two ABSOLUTE angles per
point, theta(s) (in the horizontal plane, from the Y axis toward X) and q(s) (elevation above the XY
plane):  r(s) = int_0^s u(theta, q) ds',  u = (sin theta cos q, cos theta cos q, sin q).
Discretisation: N segments of length h = l / N with constant angles (theta_k, q_k) on segment k, so that
r(s) = sum_k w_k(s) u_k with w_k(s) = clip(s - k h, 0, h) (the length of segment k below s). The
generalized coordinates are p = (theta_1..theta_N, q_1..q_N).

Equations of motion (the printed kinetic energy, eq 11, is garbled, so they are derived here from the
kinematics with Lagrange's equations). Each segment is a uniform cylinder of mass m = rho h (line density
rho, eq 12's rho), diameter D, centre r_k = r(s_k), s_k = (k + 1/2) h:
    T = sum_k [ m/2 |r_k'|^2 + I/2 |u_k'|^2 ],   I = m (h^2/12 + D^2/16)  (perpendicular moment of inertia;
                                                                              |u_k'| is the rod's rate of turn)
    V = sum_k m g z_k = rho g int_0^l z(s) ds = rho g int_0^l int_0^s sin q ds' ds   (eq 12, exact)
With a_k = du/dtheta_k = (cos th cos q, -sin th cos q, 0), b_k = du/dq_k = (-sin th sin q, -cos th sin q,
cos q) (a_k . b_k = 0, |a_k| = cos q_k, |b_k| = 1) the Jacobian of r_i has the columns w_k(s_i) a_k and
w_k(s_i) b_k, so
    M = sum_i m J_i^T J_i + I sum_k K_k^T K_k = C~ o (V V^T)
where V (2N x 3) stacks the vectors (a_1..a_N, b_1..b_N), "o" is the elementwise product and
C = m W^T W + I Id (N x N, CONSTANT, W_ik = w_k(s_i)) tiled 2 x 2 into C~. Lagrange's equations of
T = sum m/2 |J_i p'|^2 give the velocity terms c = sum_i m J_i^T (J_i' p') (+ the same for the rotation),
which is the Christoffel form dM/dt p' - 1/2 d(p'^T M p')/dp; with J_i' p' = sum_k W_ik alpha_k,
    alpha_k = d2u/dth2 th'^2 + 2 d2u/dth dq th' q' + d2u/dq2 q'^2      (d2u/dq2 = -u)
the DOF of segment k gets  c = a_k . (C alpha)_k  (theta_k)  and  b_k . (C alpha)_k  (q_k). Gravity:
dV/dtheta_k = 0, dV/dq_k = rho g h cos q_k (l - s_k)  (the density rho g cos q(s) (l - s) of eq 12).
    M(p) p'' = u - c(p, p') - g(p),  solved with numpy.linalg.solve over the batch.
M is symmetric positive definite except where a segment is vertical (cos q_k = 0: theta_k is then
undefined, the usual singularity of the (theta, q) parametrisation), never approached in the paper's tests.
Verified in tests/components/test_tentacle_arm.py: energy conservation (u = 0), M against finite-difference
Jacobians, c against finite differences of M, g against finite differences of V, convergence in N.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, PositiveFloat, PositiveInt

from pfnav.plants.base import Plant, PlantSpec
from pfnav.registry import register


@register("plant", "tentacle_arm")
class TentacleArmSpec(PlantSpec):
    """3-D tentacle arm of N rigid segments with absolute angles theta_k, q_k (tentacle eqs 12, 24-25)."""

    type: Literal["tentacle_arm"] = "tentacle_arm"
    segments: PositiveInt = Field(4, description="N; the paper's arm: 4 links of 0.2 m")
    length: PositiveFloat = Field(0.8, description="l [m]")
    density: PositiveFloat = Field(0.07, description="rho [kg/m]")
    diameter: float = Field(0.05, ge=0.0, description="D [m] (enters the segments' moment of inertia)")
    gravity: float = Field(9.81, ge=0.0, description="g [m/s^2], along -z")

    def build(self, batch=None, world=None) -> TentacleArm:
        specs = batch or [self]
        if any(s.model_dump() != self.model_dump() for s in specs):
            raise ValueError("tentacle_arm: every point of a batch must share the arm's parameters")
        return TentacleArm(self.segments, self.length, self.density, self.diameter, self.gravity)


def directions(theta: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """u, a = du/dtheta, b = du/dq, each (..., 3), for absolute angles of any shape."""
    st, ct, sq, cq = np.sin(theta), np.cos(theta), np.sin(q), np.cos(q)
    u = np.stack([st * cq, ct * cq, sq], axis=-1)
    a = np.stack([ct * cq, -st * cq, np.zeros_like(q)], axis=-1)
    b = np.stack([-st * sq, -ct * sq, cq], axis=-1)
    return u, a, b


class TentacleArm(Plant):
    task_names = ("tip_x", "tip_y", "tip_z")
    output_names = ("tip_x", "tip_y", "tip_z")

    def __init__(self, segments: int, length: float, density: float, diameter: float, gravity: float):
        n = self.segments = int(segments)
        self.length, self.density, self.diameter, self.gravity = length, density, diameter, gravity
        self.h = length / n
        self.mass = density * self.h
        self.inertia = self.mass * (self.h**2 / 12 + diameter**2 / 16)
        self.s_mid = (np.arange(n) + 0.5) * self.h
        index = [str(k) for k in range(1, n + 1)]
        self.state_names = tuple(
            [f"theta_{k}" for k in index] + [f"q_{k}" for k in index]
            + [f"theta_dot_{k}" for k in index] + [f"q_dot_{k}" for k in index]
        )
        self.control_names = tuple([f"F_theta_{k}" for k in index] + [f"F_q_{k}" for k in index])
        w = self.weights(self.s_mid)  # (N, N)
        self.C = self.mass * w.T @ w + self.inertia * np.eye(n)
        self.C2 = np.tile(self.C, (2, 2))
        self.gravity_lever = self.mass * gravity * (length - self.s_mid)  # m g (l - s_k) = sum_i m g W_ik

    # --- geometry -------------------------------------------------------------------------------------
    def weights(self, s: np.ndarray) -> np.ndarray:
        """w_k(s) = clip(s - k h, 0, h): the length of segment k below arc length s, shape (P, N)."""
        s = np.asarray(s, dtype=float)[:, None]
        return np.clip(s - np.arange(self.segments)[None, :] * self.h, 0.0, self.h)

    def split(self, state: np.ndarray):
        n = self.segments
        return state[:, :n], state[:, n : 2 * n], state[:, 2 * n : 3 * n], state[:, 3 * n :]

    def points(self, state: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Positions r(s) (B, P, 3) of the arm points at arc lengths ``s`` (P,)."""
        theta, q = self.split(state)[:2]
        u = directions(theta, q)[0]
        return np.einsum("pk,bkd->bpd", self.weights(s), u)

    def joints(self, state: np.ndarray) -> np.ndarray:
        """The segment end points r(0), r(h), ..., r(l): (B, N + 1, 3)."""
        return self.points(state, np.arange(self.segments + 1) * self.h)

    def point_jacobians(self, state: np.ndarray, s: np.ndarray) -> np.ndarray:
        """dr(s)/dp, (B, P, 3, 2N)."""
        theta, q = self.split(state)[:2]
        _, a, b = directions(theta, q)
        w = self.weights(s)
        return np.concatenate([np.einsum("pk,bkd->bpdk", w, a), np.einsum("pk,bkd->bpdk", w, b)], axis=3)

    # --- dynamics -------------------------------------------------------------------------------------
    def mass_matrix(self, state: np.ndarray) -> np.ndarray:
        theta, q = self.split(state)[:2]
        _, a, b = directions(theta, q)
        v = np.concatenate([a, b], axis=1)  # (B, 2N, 3)
        return self.C2 * np.einsum("bjd,bld->bjl", v, v)

    def velocity_terms(self, state: np.ndarray) -> np.ndarray:
        """c(p, p') = dM/dt p' - 1/2 d(p'^T M p')/dp (see the module docstring)."""
        theta, q, dtheta, dq = self.split(state)
        u, a, b = directions(theta, q)
        st, ct, sq, cq = np.sin(theta), np.cos(theta), np.sin(q), np.cos(q)
        d_tt = -np.stack([st * cq, ct * cq, np.zeros_like(q)], axis=-1)
        d_tq = np.stack([-ct * sq, st * sq, np.zeros_like(q)], axis=-1)
        alpha = d_tt * (dtheta**2)[..., None] + 2 * d_tq * (dtheta * dq)[..., None] - u * (dq**2)[..., None]
        c_alpha = np.einsum("kl,bld->bkd", self.C, alpha)
        return np.concatenate([np.einsum("bkd,bkd->bk", a, c_alpha), np.einsum("bkd,bkd->bk", b, c_alpha)], axis=1)

    def gravity_torque(self, state: np.ndarray) -> np.ndarray:
        """dE_pot/dp (eq 12): 0 for theta_k, m g (l - s_k) cos q_k for q_k."""
        q = self.split(state)[1]
        return np.concatenate([np.zeros_like(q), self.gravity_lever * np.cos(q)], axis=1)

    def potential_energy(self, state: np.ndarray) -> np.ndarray:
        return self.mass * self.gravity * self.points(state, self.s_mid)[..., 2].sum(axis=1)

    def kinetic_energy(self, state: np.ndarray) -> np.ndarray:
        n = self.segments
        velocity = state[:, 2 * n :]
        return 0.5 * np.einsum("bj,bjl,bl->b", velocity, self.mass_matrix(state), velocity)

    def accelerations(self, state: np.ndarray, control: np.ndarray) -> np.ndarray:
        rhs = control - self.velocity_terms(state) - self.gravity_torque(state)
        return np.linalg.solve(self.mass_matrix(state), rhs[..., None])[..., 0]

    def derivative(self, t, state, control):
        n = self.segments
        return np.concatenate([state[:, 2 * n :], self.accelerations(state, control)], axis=1)

    # --- task space: the tip ---------------------------------------------------------------------------
    def task_position(self, state):
        return self.points(state, np.array([self.length]))[:, 0]

    def jacobian(self, state):
        return self.point_jacobians(state, np.array([self.length]))[:, 0]

    def task_velocity(self, state):
        n = self.segments
        return np.einsum("bdm,bm->bd", self.jacobian(state), state[:, 2 * n :])

    def outputs(self, state):
        return self.task_position(state)
