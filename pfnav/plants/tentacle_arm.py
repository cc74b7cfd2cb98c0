"""A 3-D hyper-redundant (tentacle) arm of N straight segments (tentacle paper, eqs 11-12, 24-25).

Kinematics (eqs 24-25). The arm is parametrised by its arc length s in [0, l] and two ABSOLUTE angles per
point, theta(s) (in the horizontal plane, from the Y axis toward X) and q(s) (elevation above the XY
plane):  r(s) = int_0^s u(theta, q) ds',  u = (sin theta cos q, cos theta cos q, sin q).
Discretisation: N segments of length h = l / N with constant angles (theta_k, q_k) on segment k, so that
r(s) = sum_k w_k(s) u_k with w_k(s) = clip(s - k h, 0, h) (the length of segment k below s). The
generalized coordinates are p = (theta_1..theta_N, q_1..q_N).

Equations of motion (the printed kinetic energy, eq 11, is garbled, so they are derived here from the
kinematics with Lagrange's equations). Eq 11 is the kinetic energy of a STRING, rho/2 int_0^l |r'(s)|^2 ds:
with the angles constant on segment k, its part over the segment is that of a uniform rod of mass
m = rho h (line density rho, eq 12's rho) with centre r_k = r(s_k), s_k = (k + 1/2) h:
    T = sum_k [ m/2 |r_k'|^2 + I/2 |u_k'|^2 ],   I = m h^2/12  (the rod's mass spread along its length;
                                                                |u_k'| is the rod's rate of turn)
    V = sum_k m g z_k = rho g int_0^l z(s) ds = rho g int_0^l int_0^s sin q ds' ds   (eq 12, exact)
(the cross-section's rotary inertia m D^2/16 of a thick rod is not in eq 11: ablation ``rotary_inertia``).
With a_k = du/dtheta_k = (cos th cos q, -sin th cos q, 0), b_k = du/dq_k = (-sin th sin q, -cos th sin q,
cos q) (a_k . b_k = 0, |a_k| = cos q_k, |b_k| = 1) the Jacobian of r_i has the columns w_k(s_i) a_k and
w_k(s_i) b_k, so
    M = sum_i m J_i^T J_i + I sum_k K_k^T K_k = C~ o (V V^T)
where V (2N x 3) stacks the vectors (a_1..a_N, b_1..b_N), "o" is the elementwise product and
C = m W^T W + I Id (N x N, CONSTANT, W_ik = w_k(s_i)) tiled 2 x 2 into C~. Lagrange's equations of
T = sum m/2 |J_i p'|^2 give the velocity terms c = sum_i m J_i^T (J_i' p') (+ the same for the rotation),
which is the Christoffel form dM/dt p' - 1/2 d(p'^T M p')/dp; with J_i' p' = sum_k W_ik alpha_k,
    alpha_k = d2u/dth2 th'^2 + 2 d2u/dth dq th' q' + d2u/dq2 q'^2      (d2u/dq2 = -u)
the DOF of segment k gets  c = a_k . (C alpha)_k  (theta_k)  and  b_k . (C alpha)_k  (q_k): the squared
rates are the centrifugal terms, the product th' q' the Coriolis term. Gravity:
dV/dtheta_k = 0, dV/dq_k = rho g h cos q_k (l - s_k)  (the density rho g cos q(s) (l - s) of eq 12).
    M(p) p'' = u - c(p, p') - g(p),  solved with xp.linalg.solve over the batch (numpy, or jax.numpy under jit).
M is symmetric positive definite except where a segment is vertical (cos q_k = 0: theta_k is then
undefined, the usual singularity of the (theta, q) parametrisation), never approached in the paper's tests.
Gravity along a unit direction g^ (default (0, 0, -1), eq 12): dV/dtheta_k = -m g (l - s_k) g^ . a_k,
dV/dq_k = -m g (l - s_k) g^ . b_k (= the above for g^ = -z). Another direction only rotates the world; the
hanging-chain check uses g^ = -y so that the hanging arm lies where (theta, q) = (pi, 0) is regular.

Analytic Jacobian of the state derivative (for the implicit solver, :meth:`derivative_jacobian`). The
inertial force is M A + c = (a_k . (C beta)_k, b_k . (C beta)_k) with beta_k = u_k'' = a_k A_thk + b_k A_qk
+ alpha_k (the acceleration of the unit vector u_k), so with u_ij = d^i/dtheta^i d^j/dq^j u,
    dR/dv_m = C~_jm (v_j . gamma_m),  gamma = d alpha / d(theta', q') = (2 u_20 th' + 2 u_11 q', 2 u_11 th'
              + 2 u_02 q');
    dR/dp_m = C~_jm (v_j . delta_m) + [the 2 x 2 block of segment k: (u_20, u_11; u_11, u_02) . (C beta)_k],
              delta = d beta / d(theta, q) (third derivatives of u),
and M dA = du - dg - dR (implicit differentiation of M A + c = u - g at the current A).

Ablations (issue 18; ``ablate: [...]`` on the plant, see ``TentacleArmSpec.ablations``): each breaks one
ingredient of the model. The mass distribution, the frame, the gravity sign and the mass scale enter C, the
gravity lever and the frame matrix P (world = P (angle frame)), so the analytic Jacobian stays exact; M's
diagonal and the velocity terms are dropped in the formulas, and that arm's Jacobian is taken by batched
central differences.

Verified in tests/components/test_tentacle_arm.py: energy conservation (u = 0), M against finite-difference
Jacobians, c against finite differences of M, g against finite differences of V, the analytic Jacobian
against finite differences, convergence in N; in tests/sim/test_compiled_tentacle.py the analytic Jacobian
(plant and terms) against jax.jacfwd of the whole derivative, to rounding. It is kept rather than replaced by
jacfwd because jacfwd measured slower: its compile (5-10 s a structure) and, at N = 32, its batched 64 x 64
solves under vmap (~50 ms a Jacobian against 8 ms).
"""

from __future__ import annotations

import warnings
from typing import ClassVar, Literal

import numpy as np
from pydantic import Field, PositiveFloat, PositiveInt, model_validator

from pfnav.arrays import is_jax, namespace
from pfnav.plants.base import Plant, PlantSpec
from pfnav.registry import register

VERTICAL_COS = 1e-3  # |cos q| below it: a segment at the vertical, the (theta, q) chart's singularity
VERTICAL_WARNING = (
    "tentacle_arm: a segment reached the vertical (|cos q| < 1e-3), where theta is undefined and the mass "
    "matrix singular: the point is reported failed (non-finite accelerations). A passive arm under the "
    "paper's -z gravity falls there; give gravity_direction a horizontal axis (e.g. [0, -1, 0], as "
    "hanging_chain.yaml) so that the hanging arm lies at a regular point of the angles.")
MASS_ERROR = 1.1  # ablation mass_error: the arm 10 % heavier than its nominal rho
# the ablations whose formulas the analytic Jacobian does not follow (finite differences instead)
_NOT_ANALYTIC = frozenset({"inertia_coupling", "coriolis", "centrifugal"})


@register("plant", "tentacle_arm")
class TentacleArmSpec(PlantSpec):
    """3-D tentacle arm of N rigid segments with absolute angles theta_k, q_k (tentacle eqs 11-12, 24-25)."""

    type: Literal["tentacle_arm"] = "tentacle_arm"
    segments: PositiveInt = Field(4, description="N; the paper's arm: 4 links of 0.2 m")
    length: PositiveFloat = Field(0.8, description="l [m]")
    density: PositiveFloat = Field(0.07, description="rho [kg/m]")
    diameter: float = Field(0.05, ge=0.0, description="D [m]: the arm's surface radius D/2 for clearances (and "
                            "the rotary inertia m D^2/16 of ablation rotary_inertia; eq 11 has none)")
    gravity: float = Field(9.81, ge=0.0, description="g [m/s^2], along gravity_direction")
    gravity_direction: tuple[float, float, float] = Field(
        (0.0, 0.0, -1.0), description="unit vector of gravity (eq 12: -z); normalised")

    ablations: ClassVar[dict[str, str]] = {
        "gravity_sign": "gravity points along -gravity_direction (eq 12 with -rho g: E_pot falls with z)",
        "point_masses": "each segment's mass rho h lumped at its end, no spread along it (eq 11-12's uniform "
                        "density rho along s replaced by N point masses)",
        "mirrored_theta": "theta measured from X toward Y: x = int cos theta cos q, y = int sin theta cos q "
                          "(eq 24 mirrored in the plane x = y)",
        "mirrored_q": "q measured downward: z = -int sin q ds (eq 24 mirrored in z = 0)",
        "rotary_inertia": "adds the cross-section's rotary inertia m D^2/16 per segment (a thick rod), which "
                          "eq 11's string does not have",
        "inertia_coupling": "keeps only M's diagonal: no inertial coupling between the coordinates (eq 11's "
                            "integrals of the velocities squared, cross terms dropped)",
        "coriolis": "drops the Coriolis terms (the products theta_k' q_k') of Lagrange's equations 9-10",
        "centrifugal": "drops the centrifugal terms (theta_k'^2, q_k'^2) of Lagrange's equations 9-10",
        "inertia_x10": "the kinetic energy (eq 11) times 10, gravity unchanged",
        "mass_error": "the arm 10 % heavier than its nominal rho (eq 11-12 with 1.1 rho: inertia and gravity), "
                      "which the gravity compensation (nominal rho, eq 12) does not know",
    }

    @model_validator(mode="after")
    def _direction(self):
        if not np.linalg.norm(self.gravity_direction) > 0:
            raise ValueError("gravity_direction must be a non-zero vector")
        return self

    def build(self, batch=None, world=None) -> TentacleArm:
        specs = batch or [self]
        if any(s.model_dump() != self.model_dump() for s in specs):
            raise ValueError("tentacle_arm: every point of a batch must share the arm's parameters")
        return TentacleArm(self.segments, self.length, self.density, self.diameter, self.gravity,
                           self.gravity_direction, tuple(name for name in self.ablations if self.ablated(name)))


def unit_derivative(theta: np.ndarray, q: np.ndarray, i: int, j: int) -> np.ndarray:
    """u_ij = d^i/dtheta^i d^j/dq^j u(theta, q), (..., 3): each derivative shifts sin/cos by pi/2."""
    xp = namespace(theta, q)
    st, ct = xp.sin(theta + i * np.pi / 2), xp.cos(theta + i * np.pi / 2)
    cq = xp.cos(q + j * np.pi / 2)
    z = xp.sin(q + j * np.pi / 2) if i == 0 else xp.zeros_like(q)
    return xp.stack([st * cq, ct * cq, z], axis=-1)


def directions(theta: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """u, a = du/dtheta, b = du/dq, each (..., 3), for absolute angles of any shape."""
    xp = namespace(theta, q)
    st, ct, sq, cq = xp.sin(theta), xp.cos(theta), xp.sin(q), xp.cos(q)
    u = xp.stack([st * cq, ct * cq, sq], axis=-1)
    a = xp.stack([ct * cq, -st * cq, xp.zeros_like(q)], axis=-1)
    b = xp.stack([-st * sq, -ct * sq, cq], axis=-1)
    return u, a, b


class TentacleArm(Plant):
    task_names = ("tip_x", "tip_y", "tip_z")
    output_names = ("tip_x", "tip_y", "tip_z")

    def __init__(self, segments: int, length: float, density: float, diameter: float, gravity: float,
                 gravity_direction=(0.0, 0.0, -1.0), ablate: tuple[str, ...] = ()):
        n = self.segments = int(segments)
        unknown = set(ablate) - set(TentacleArmSpec.ablations)
        if unknown:
            raise KeyError(f"TentacleArm declares no ablation {sorted(unknown)}")
        # the NOMINAL parameters (what a controller or an analysis may know); the ablations act below
        self.length, self.density, self.diameter, self.gravity = length, density, diameter, gravity
        self.gravity_direction = np.asarray(gravity_direction, float) / np.linalg.norm(gravity_direction)
        self.ablate = tuple(ablate)
        self._warned = False
        self.h = length / n
        self.s_mid = (np.arange(n) + 0.5) * self.h
        index = [str(k) for k in range(1, n + 1)]
        self.state_names = tuple(
            [f"theta_{k}" for k in index] + [f"q_{k}" for k in index]
            + [f"theta_dot_{k}" for k in index] + [f"q_dot_{k}" for k in index]
        )
        self.control_names = tuple([f"F_theta_{k}" for k in index] + [f"F_q_{k}" for k in index])
        # the bodies: N uniform rods (centres s_k, spread m h^2/12), or N point masses at the segment ends
        lumped = "point_masses" in ablate
        self.mass = density * self.h * (MASS_ERROR if "mass_error" in ablate else 1.0)
        self.s_mass = (np.arange(n) + 1.0) * self.h if lumped else self.s_mid
        self.inertia = self.mass * ((0.0 if lumped else self.h**2 / 12)
                                    + (diameter**2 / 16 if "rotary_inertia" in ablate else 0.0))
        w = self.weights(self.s_mass)  # (N, N)
        self.C = (self.mass * w.T @ w + self.inertia * np.eye(n)) * (10.0 if "inertia_x10" in ablate else 1.0)
        self.C2 = np.tile(self.C, (2, 2))
        # world = frame @ (the angle frame of eq 24); gravity seen in the angle frame, with its sign
        self.frame = np.diag([1.0, 1.0, -1.0 if "mirrored_q" in ablate else 1.0])
        if "mirrored_theta" in ablate:
            self.frame = self.frame[[1, 0, 2]]
        self.gravity_world = -self.gravity_direction if "gravity_sign" in ablate else self.gravity_direction
        self.gravity_angles = self.frame.T @ self.gravity_world
        self.gravity_lever = self.mass * gravity * w.sum(axis=0)  # sum_i m g W_ik (rods: m g (l - s_k))

    # --- geometry -------------------------------------------------------------------------------------
    def weights(self, s: np.ndarray) -> np.ndarray:
        """w_k(s) = clip(s - k h, 0, h): the length of segment k below arc length s, shape (P, N)."""
        xp = namespace(s)
        s = xp.asarray(s, dtype=float)[:, None]
        return xp.clip(s - np.arange(self.segments)[None, :] * self.h, 0.0, self.h)

    def split(self, state: np.ndarray):
        n = self.segments
        return state[:, :n], state[:, n : 2 * n], state[:, 2 * n : 3 * n], state[:, 3 * n :]

    def points(self, state: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Positions r(s) (B, P, 3) of the arm points at arc lengths ``s`` (P,)."""
        theta, q = self.split(state)[:2]
        u = directions(theta, q)[0] @ self.frame.T
        return namespace(state, s).einsum("pk,bkd->bpd", self.weights(s), u)

    def joints(self, state: np.ndarray) -> np.ndarray:
        """The segment end points r(0), r(h), ..., r(l): (B, N + 1, 3)."""
        return self.points(state, np.arange(self.segments + 1) * self.h)

    def point_jacobians(self, state: np.ndarray, s: np.ndarray) -> np.ndarray:
        """dr(s)/dp, (B, P, 3, 2N)."""
        theta, q = self.split(state)[:2]
        _, a, b = (v @ self.frame.T for v in directions(theta, q))
        w = self.weights(s)
        xp = namespace(state, s)
        return xp.concatenate([xp.einsum("pk,bkd->bpdk", w, a), xp.einsum("pk,bkd->bpdk", w, b)], axis=3)

    def generalized_force(self, state: np.ndarray, s: np.ndarray, force: np.ndarray) -> np.ndarray:
        """sum_i J(s_i)^T f_i (B, 2N) for forces ``force`` (B, P, 3) at arc lengths ``s`` (P,), without forming
        the Jacobians: theta_k gets a_k . F_k and q_k gets b_k . F_k, F_k = sum_i w_k(s_i) f_i."""
        theta, q = self.split(state)[:2]
        _, a, b = (v @ self.frame.T for v in directions(theta, q))
        xp = namespace(state, s, force)
        pulled = xp.einsum("pk,bpd->bkd", self.weights(s), force)
        return xp.concatenate([xp.sum(a * pulled, axis=2), xp.sum(b * pulled, axis=2)], axis=1)

    # --- dynamics -------------------------------------------------------------------------------------
    def mass_matrix(self, state: np.ndarray) -> np.ndarray:
        theta, q = self.split(state)[:2]
        _, a, b = directions(theta, q)
        xp = namespace(state)
        v = xp.concatenate([a, b], axis=1)  # (B, 2N, 3)
        mass = self.C2 * xp.einsum("bjd,bld->bjl", v, v)
        if "inertia_coupling" in self.ablate:
            return xp.einsum("bjj->bj", mass)[:, :, None] * np.eye(mass.shape[1])
        return mass

    def velocity_terms(self, state: np.ndarray) -> np.ndarray:
        """c(p, p') = dM/dt p' - 1/2 d(p'^T M p')/dp (see the module docstring)."""
        theta, q, dtheta, dq = self.split(state)
        u, a, b = directions(theta, q)
        xp = namespace(state)
        st, ct, sq, cq = xp.sin(theta), xp.cos(theta), xp.sin(q), xp.cos(q)
        d_tt = -xp.stack([st * cq, ct * cq, xp.zeros_like(q)], axis=-1)
        d_tq = xp.stack([-ct * sq, st * sq, xp.zeros_like(q)], axis=-1)
        centrifugal = d_tt * (dtheta**2)[..., None] - u * (dq**2)[..., None]
        coriolis = 2 * d_tq * (dtheta * dq)[..., None]
        alpha = (0.0 * centrifugal if "centrifugal" in self.ablate else centrifugal) + (
            0.0 * coriolis if "coriolis" in self.ablate else coriolis)  # an array even with both dropped
        c_alpha = xp.einsum("kl,bld->bkd", self.C, alpha)
        return xp.concatenate([xp.einsum("bkd,bkd->bk", a, c_alpha), xp.einsum("bkd,bkd->bk", b, c_alpha)], axis=1)

    def gravity_torque(self, state: np.ndarray) -> np.ndarray:
        """dE_pot/dp (eq 12): -m g (l - s_k) g^ . (a_k, b_k); for g^ = -z: 0 and m g (l - s_k) cos q_k."""
        theta, q = self.split(state)[:2]
        _, a, b = directions(theta, q)
        lever = -self.gravity_lever
        return namespace(state).concatenate([lever * (a @ self.gravity_angles), lever * (b @ self.gravity_angles)],
                                            axis=1)

    def gravity_torque_jacobian(self, state: np.ndarray) -> np.ndarray:
        """d(gravity_torque)/dp, (B, 2N, 2N): block diagonal, the 2 x 2 block of segment k from u_20, u_11, u_02."""
        theta, q = self.split(state)[:2]
        g = self.gravity_angles
        lever = -self.gravity_lever
        blocks = [lever * (unit_derivative(theta, q, i, j) @ g) for i, j in ((2, 0), (1, 1), (0, 2))]
        return _block_diagonal(blocks[0], blocks[1], blocks[1], blocks[2])

    def potential_energy(self, state: np.ndarray) -> np.ndarray:
        heights = -self.points(state, self.s_mass) @ self.gravity_world
        return self.mass * self.gravity * heights.sum(axis=1)

    def kinetic_energy(self, state: np.ndarray) -> np.ndarray:
        n = self.segments
        velocity = state[:, 2 * n :]
        return 0.5 * namespace(state).einsum("bj,bjl,bl->b", velocity, self.mass_matrix(state), velocity)

    def accelerations(self, state: np.ndarray, control: np.ndarray) -> np.ndarray:
        """M^-1 (u - c - g); NaN for a point with a segment at the vertical (|cos q_k| < VERTICAL_COS), where
        theta_k is undefined and M singular: the integrator then reports the point failed instead of
        shrinking its steps toward the singularity (a stall), and a warning names the reason."""
        xp = namespace(state, control)
        rhs = control - self.velocity_terms(state) - self.gravity_torque(state)
        vertical = xp.min(xp.abs(xp.cos(self.split(state)[1])), axis=1) < VERTICAL_COS
        if not is_jax(vertical) and np.any(vertical) and not self._warned:  # traced: the run fails, unnamed
            self._warned = True
            warnings.warn(VERTICAL_WARNING, RuntimeWarning, stacklevel=2)
        mass = xp.where(vertical[:, None, None], np.eye(rhs.shape[1]), self.mass_matrix(state))
        return xp.where(vertical[:, None], np.nan, xp.linalg.solve(mass, rhs[..., None])[..., 0])

    def derivative(self, t, state, control):
        n = self.segments
        return namespace(state, control).concatenate([state[:, 2 * n :], self.accelerations(state, control)], axis=1)

    def derivative_jacobian(self, t, state, control, control_jacobian) -> np.ndarray:
        """d derivative / d state (B, 4N, 4N) when the control depends on the state with
        ``control_jacobian`` = du/dx (B, 2N, 4N): M^-1 (du/dx - dg/dx - dR/dx) in the velocity rows."""
        if _NOT_ANALYTIC & set(self.ablate):
            jac_x, jac_u = self._finite_difference_jacobian(t, state, control)
            return jac_x + np.einsum("bim,bmj->bij", jac_u, control_jacobian)
        n, m = self.segments, 2 * self.segments
        theta, q, dth, dq = self.split(state)
        mass = self.mass_matrix(state)
        accel = self.accelerations(state, control)
        a_th, a_q = accel[:, :n], accel[:, n:]
        u = {(i, j): unit_derivative(theta, q, i, j) for i in range(4) for j in range(4) if i + j <= 3}
        v = np.concatenate([u[1, 0], u[0, 1]], axis=1)  # (B, 2N, 3): the vectors a_k, b_k
        col = lambda x: x[..., None]  # noqa: E731
        alpha = u[2, 0] * col(dth**2) + 2 * u[1, 1] * col(dth * dq) + u[0, 2] * col(dq**2)
        beta = u[1, 0] * col(a_th) + u[0, 1] * col(a_q) + alpha
        c_beta = np.einsum("kl,bld->bkd", self.C, beta)
        gamma = np.concatenate([2 * u[2, 0] * col(dth) + 2 * u[1, 1] * col(dq),
                                2 * u[1, 1] * col(dth) + 2 * u[0, 2] * col(dq)], axis=1)
        delta = np.concatenate([
            u[2, 0] * col(a_th) + u[1, 1] * col(a_q) + u[3, 0] * col(dth**2) + 2 * u[2, 1] * col(dth * dq)
            + u[1, 2] * col(dq**2),
            u[1, 1] * col(a_th) + u[0, 2] * col(a_q) + u[2, 1] * col(dth**2) + 2 * u[1, 2] * col(dth * dq)
            + u[0, 3] * col(dq**2)], axis=1)
        dr_dv = self.C2 * np.einsum("bjd,bmd->bjm", v, gamma)
        dr_dp = self.C2 * np.einsum("bjd,bmd->bjm", v, delta)
        dr_dp += _block_diagonal(*(np.einsum("bkd,bkd->bk", u[i, j], c_beta)
                                   for i, j in ((2, 0), (1, 1), (1, 1), (0, 2))))
        rhs = control_jacobian - np.concatenate([self.gravity_torque_jacobian(state) + dr_dp, dr_dv], axis=2)
        top = np.concatenate([np.zeros((len(state), m, m)), np.eye(m)[None].repeat(len(state), 0)], axis=2)
        return np.concatenate([top, np.linalg.solve(mass, rhs)], axis=1)  # M dA = du - dg - dR

    def _finite_difference_jacobian(self, t, state, control, eps: float = 1e-7):
        """Batched central differences of :meth:`derivative` (the ablated arm; one call for all columns)."""
        batch, n_x = state.shape
        n_u = control.shape[1]
        x = np.concatenate([state, control], axis=1)
        steps = eps * np.maximum(1.0, np.abs(x))
        shifted = x[:, None, :] + np.stack([np.diag(steps[b]) for b in range(batch)])[:, :, :]  # (B, k, k)
        both = np.concatenate([shifted, 2 * x[:, None, :] - shifted], axis=1).reshape(-1, n_x + n_u)
        f = self.derivative(t, both[:, :n_x], both[:, n_x:]).reshape(batch, 2, n_x + n_u, n_x)
        jac = np.swapaxes((f[:, 0] - f[:, 1]) / (2 * steps[:, :, None]), 1, 2)  # (B, n_x, k)
        return jac[:, :, :n_x], jac[:, :, n_x:]

    # --- task space: the tip ---------------------------------------------------------------------------
    def task_position(self, state):
        return self.points(state, np.array([self.length]))[:, 0]

    def jacobian(self, state):
        return self.point_jacobians(state, np.array([self.length]))[:, 0]

    def task_velocity(self, state):
        n = self.segments
        return namespace(state).einsum("bdm,bm->bd", self.jacobian(state), state[:, 2 * n :])

    def outputs(self, state):
        return self.task_position(state)


def _block_diagonal(tt: np.ndarray, tq: np.ndarray, qt: np.ndarray, qq: np.ndarray) -> np.ndarray:
    """(B, 2N, 2N) with the per-segment 2 x 2 blocks (theta_k, q_k) x (theta_k, q_k) given as (B, N) each."""
    batch, n = tt.shape
    out = np.zeros((batch, 2 * n, 2 * n))
    k = np.arange(n)
    out[:, k, k], out[:, k, n + k], out[:, n + k, k], out[:, n + k, n + k] = tt, tq, qt, qq
    return out
