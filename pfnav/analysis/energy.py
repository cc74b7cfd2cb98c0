"""Work-energy balance of every mechanical run (issue 18 item 3).

For a mechanical plant with generalized coordinates q, generalized forces u and a declared non-control
power P_loss (viscous damping, the disturbances a plant adds), Lagrange's equations give

    E(t) - E(0) = int_0^t (q' . u - P_loss) dt,        E = kinetic + potential energy.

E is computed here from each plant's GEOMETRY (the bodies' velocities and heights), never from the plant's
mass matrix, Coriolis or gravity code, so a dropped or misprinted term of the equations of motion shows up
as a residual R(t) = E(t) - E(0) - int (q' . u - P_loss) dt. The integral is the trapezoid rule over the
recorded samples (``sim.record_dt``) on ``solve_ivp`` runs; on RK4 runs both engines integrate it through
RK4's own stages (the power at each stage, weighted as the state's), so it is as accurate as the state and
needs no quadrature of the samples.

Metrics (:meth:`EnergyBalance.columns`):
- ``energy_scale`` [J]: the energy the run moves, max(max_t kinetic, max_t V - min_t V, int |q' . u| dt,
  int |P_loss| dt); ``energy_residual`` = max_t |R(t)| / energy_scale.
- ``energy_tolerance`` (relative, like the residual): integrator + quadrature + round-off,
    RK4:        (omega T) (omega dt)^4 / 6       global error of a 4th-order method: a local energy error
                                                 <= 2 (omega dt)^5 / 120 of E per step (RK4's error constant
                                                 1/120 for e^(omega dt), doubled for E ~ x^2), times T / dt
                                                 steps, is (omega T) (omega dt)^4 / 60: a 10x margin;
    solve_ivp:  100 rtol (1 + omega T)           no order bound: rtol per step, as a step count ~ omega T;
    trapezoid:  max_t |W(t) - W_2(t)|            Richardson's estimate of the rule's error at record_dt, W_2
                                                 the rule over every other sample (2 record_dt): the error of
                                                 a rule of order p is |W - W_2| / (2^p - 1), so this is the
                                                 estimate where P jumps (p = 1) and 3x it where P is smooth
                                                 (p = 2); it assumes the samples resolve P (Limits);
    round-off:  1e-12 (1 + samples).
  omega is the fastest rate the run exercises, from the samples: max over the states of
  sqrt(max |x''| / (range(x) / 2)) (omega of x = A cos omega t), x'' from second differences; for a point
  that stopped before its third sample, pi / record_dt (the fastest rate the sampling could hide).
- ``energy_balance`` = energy_residual / energy_tolerance: the `check` (:func:`energy_check`) is <= 1.

Limits (measured): on ``solve_ivp`` runs the samples must resolve the power P = q' . u - P_loss (a transient
faster than ``record_dt`` makes the quadrature, not the physics, dominate). On RK4 runs the work comes from
the stages (``work=`` in :meth:`EnergyBalance.update`), so the residual is RK4's own error; the order bound
below assumes a smooth right-hand side. A control that switches inside a step (harmonic_smc's sign law)
makes RK4 first order: the scenario's residual is 3.9 % / 2.0 % / 1.0 % of its 55 J at dt 10 / 5 / 2.5 ms,
so such runs are checked by that convergence under step refinement, not by the order bound.
Frozen rows (a point stopped early) end the work at the point's final time (:meth:`EnergyBalance.stop`).

The energies, by plant (q, u as the plant defines them):
- point_mass_1d: m v^2 / 2, q' . u = v u.
- point_mass_2d: m |v|^2 / 2, P_loss = m kd |v|^2 (x'' = u/m - kd x', attractor_dynamics eqs 9-10).
- polar_arm: M |p'|^2 / 2 with the gripper p = r (cos theta, sin theta) differentiated by the chain rule
  (vector_potential eq 20), q' . u = theta' tau + r' F.
- unicycle_dynamic: m vC^2 / 2 + J omega^2 / 2, P_loss = N_t vC + N_r omega (harmonic_smc eqs 2-3).
- tentacle_arm: N uniform cylinders (mass rho h, length h, diameter D) along u(theta, q) = (sin theta cos q,
  cos theta cos q, sin q) (eqs 24-25): sum m |v_c|^2 / 2 + I |u'|^2 / 2 with I = m h^2/12 (+ m D^2/16 under
  the plant's rotary_inertia: a solid cylinder about a diameter through its centre; no spin about its own
  axis, which the angles do not describe) and V = sum m g h_c (the centres' heights against the gravity
  direction, eq 12).
"""

from __future__ import annotations

import numpy as np

from pfnav.arrays import namespace

RK4_CONSTANT = 1 / 6  # (omega T)(omega dt)^4 / 6: 10x the 1/60 that RK4's error constant gives (see above)
SOLVE_IVP_MARGIN = 100.0
ROUNDOFF = 1e-12


def _per_point(value, batch: int) -> np.ndarray:
    """A plant parameter (a number, (B,) or (B, 1)) as (B,)."""
    xp = namespace(value)
    return xp.broadcast_to(xp.ravel(xp.asarray(value, dtype=float)), (batch,))


class EnergyModel:
    """E = kinetic + potential (B,), the control power q' . u and the declared P_loss, for one plant."""

    def __init__(self, plant):
        self.plant = plant

    def kinetic(self, state: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def potential(self, state: np.ndarray) -> np.ndarray:
        return namespace(state).zeros(state.shape[0])

    def velocity(self, state: np.ndarray) -> np.ndarray:
        """q', paired with the plant's generalized forces u."""
        raise NotImplementedError

    def loss_power(self, t: float, state: np.ndarray) -> np.ndarray:
        return namespace(state).zeros(state.shape[0])

    def control_power(self, state: np.ndarray, control: np.ndarray) -> np.ndarray:
        return namespace(state, control).sum(self.velocity(state) * control, axis=1)

    def power(self, t: float, state: np.ndarray, control: np.ndarray) -> np.ndarray:
        """q' . u - P_loss: the rate of the work the balance integrates (both engines, at RK4's stages)."""
        return self.control_power(state, control) - self.loss_power(t, state)


class PointMass1DEnergy(EnergyModel):
    def kinetic(self, state):
        return 0.5 * _per_point(self.plant.mass, len(state)) * state[:, 1] ** 2

    def velocity(self, state):
        return state[:, 1:2]


class PointMass2DEnergy(EnergyModel):
    def kinetic(self, state):
        return 0.5 * _per_point(self.plant.mass, len(state)) * namespace(state).sum(state[:, 2:4] ** 2, axis=1)

    def velocity(self, state):
        return state[:, 2:4]

    def loss_power(self, t, state):
        b = len(state)
        speed_sq = namespace(state).sum(state[:, 2:4] ** 2, axis=1)
        return _per_point(self.plant.mass, b) * _per_point(self.plant.damping, b) * speed_sq


class PolarArmEnergy(EnergyModel):
    def kinetic(self, state):
        theta, r, theta_dot, r_dot = state.T
        xp = namespace(state)
        vx = r_dot * xp.cos(theta) - r * theta_dot * xp.sin(theta)  # d/dt r cos theta
        vy = r_dot * xp.sin(theta) + r * theta_dot * xp.cos(theta)  # d/dt r sin theta
        return 0.5 * _per_point(self.plant.mass, len(state)) * (vx**2 + vy**2)

    def velocity(self, state):
        return state[:, 2:4]


class UnicycleEnergy(EnergyModel):
    def kinetic(self, state):
        b = len(state)
        return 0.5 * (_per_point(self.plant.mass, b) * state[:, 3] ** 2
                      + _per_point(self.plant.inertia, b) * state[:, 4] ** 2)

    def velocity(self, state):
        return state[:, 3:5]

    def loss_power(self, t, state):
        n_t, n_r = self.plant.disturbances(t)
        b = len(state)
        return _per_point(n_t, b) * state[:, 3] + _per_point(n_r, b) * state[:, 4]


class TentacleEnergy(EnergyModel):
    """Uniform cylinders along the absolute angles; see the module docstring."""

    def __init__(self, plant):
        super().__init__(plant)
        n = self.n = int(plant.segments)
        self.h = float(plant.length) / n
        self.m = float(plant.density) * self.h
        # a uniform rod's spread about its centre, h^2/12 (eq 11's string has no cross-section: the thick rod's
        # D^2/16 only under the plant's `rotary_inertia` ablation, which models it)
        thick = "rotary_inertia" in getattr(plant, "ablate", ())
        self.inertia = self.m * (self.h**2 / 12 + (float(plant.diameter) ** 2 / 16 if thick else 0.0))
        xp = namespace(plant.gravity_direction)  # an argument of the compiled program there
        down = xp.asarray(plant.gravity_direction, dtype=float)
        self.down = down / xp.linalg.norm(down)
        self.g = float(plant.gravity)
        # centre of rod k = h * sum_{j<k} u_j + h/2 u_k: a lower-triangular lever matrix
        self.lever = self.h * (np.tril(np.ones((n, n)), -1) + 0.5 * np.eye(n))

    def _directions(self, state):
        n = self.n
        theta, q, theta_dot, q_dot = state[:, :n], state[:, n:2 * n], state[:, 2 * n:3 * n], state[:, 3 * n:]
        xp = namespace(state)
        st, ct, sq, cq = xp.sin(theta), xp.cos(theta), xp.sin(q), xp.cos(q)
        u = xp.stack([st * cq, ct * cq, sq], axis=-1)
        u_dot = xp.stack([ct * cq * theta_dot - st * sq * q_dot,
                          -st * cq * theta_dot - ct * sq * q_dot,
                          cq * q_dot], axis=-1)
        return u, u_dot

    def kinetic(self, state):
        _, u_dot = self._directions(state)
        xp = namespace(state)
        v_centre = xp.einsum("kj,bjd->bkd", self.lever, u_dot)
        return 0.5 * self.m * xp.sum(v_centre**2, axis=(1, 2)) + 0.5 * self.inertia * xp.sum(u_dot**2, axis=(1, 2))

    def potential(self, state):
        u, _ = self._directions(state)
        xp = namespace(state)
        centres = xp.einsum("kj,bjd->bkd", self.lever, u)
        return -self.m * self.g * xp.sum(centres @ self.down, axis=1)

    def velocity(self, state):
        return state[:, 2 * self.n:]


MODELS = {
    "pfnav.plants.point_mass_1d.PointMass1D": PointMass1DEnergy,
    "pfnav.plants.point_mass_2d.PointMass2D": PointMass2DEnergy,
    "pfnav.plants.polar_arm.PolarArm": PolarArmEnergy,
    "pfnav.plants.unicycle_dynamic.UnicycleDynamic": UnicycleEnergy,
    "pfnav.plants.tentacle_arm.TentacleArm": TentacleEnergy,
}


def energy_model(plant) -> EnergyModel | None:
    """The energy model of a mechanical plant (its class or a base class in :data:`MODELS`), else None."""
    for cls in type(plant).__mro__:
        model = MODELS.get(f"{cls.__module__}.{cls.__qualname__}")
        if model is not None:
            return model(plant)
    return None


def energy_balance(plant, sim, t: np.ndarray, batch: int) -> EnergyBalance | None:
    """The accumulator for :class:`~pfnav.analysis.metrics.MetricStream`, or None for a plant without mass."""
    model = energy_model(plant)
    return None if model is None else EnergyBalance(model, sim, t, batch)


class EnergyBalance:
    """R(t) = E(t) - E(0) - int (q' . u - P_loss) dt, accumulated sample by sample (trapezoid rule) with
    what its tolerance needs: the energy's range, |work|, the rule over every other sample, the states'
    curvature."""

    def __init__(self, model: EnergyModel, sim, t: np.ndarray, batch: int):
        self.model, self.sim, self.t = model, sim, t
        zeros = np.zeros(batch)
        self.energy0 = None
        self.work, self.residual_max = zeros.copy(), zeros.copy()
        self.kinetic_max, self.abs_work, self.abs_loss = zeros.copy(), zeros.copy(), zeros.copy()
        self.potential_min, self.potential_max = np.full(batch, np.inf), np.full(batch, -np.inf)
        self.work_coarse = zeros.copy()  # the trapezoid rule over every other sample (Richardson)
        self.quadrature = zeros.copy()  # max_t |W(t) - W_coarse(t)| at the even samples
        self.state_curvature = None  # max |x_i - 2 x_(i-1) + x_(i-2)| per state
        self.state_min = self.state_max = None
        self.power, self.states = [], []  # the last two samples
        self.last_row = np.full(batch, len(t) - 1)
        self.final_time = np.full(batch, np.inf)  # a point that stops early: its state is frozen after it

    def stop(self, points: np.ndarray, final_time: np.ndarray) -> None:
        """Points (mask) that stopped at ``final_time`` (B,): the work ends there, not at their last sample."""
        self.final_time = np.where(points, final_time, self.final_time)

    # the accumulators a compiled engine carries between samples (pfnav.sim.compiled)
    CARRY = ("energy0", "work", "residual_max", "kinetic_max", "abs_work", "abs_loss", "potential_min",
             "potential_max", "work_coarse", "quadrature", "state_curvature", "state_min", "state_max", "power",
             "states", "last_control", "last_loss", "last_row", "final_time")

    def update(self, i, state: np.ndarray, control: np.ndarray, within: np.ndarray | None,
               work: np.ndarray | None = None, times=None) -> None:
        """Sample ``i`` of the batch: ``control`` the total generalized force there; ``within`` the points
        whose rows include it (None: all). ``work``: int (q' . u - P_loss) dt since t = 0 if the integrator
        accumulates it through its stages (then no quadrature is needed), else the trapezoid rule here.

        Array code (pfnav.arrays): the compiled engine runs it with a traced ``i`` >= 1 and ``times`` = (t_i,
        t_(i-1), t_(i-2)); sample 0 always runs eagerly and sets the windows (two samples each)."""
        model = self.model
        xp = namespace(state, control)
        if times is None:
            times = (self.t[i], self.t[i - 1] if i else 0.0, self.t[i - 2] if i >= 2 else 0.0)
        t_i, t_1, t_2 = times
        kinetic, potential = model.kinetic(state), model.potential(state)
        energy = kinetic + potential
        loss = model.loss_power(t_i, state)
        control_power = model.control_power(state, control)
        power = control_power - loss
        keep = xp.ones(len(state), dtype=bool) if within is None else within
        if self.energy0 is None:  # sample 0
            self.energy0 = energy
            self.state_min, self.state_max = state + 0.0, state + 0.0
            self.state_curvature = xp.zeros_like(state)
            self.power, self.states = [power, power], [state, state]
        else:
            step = xp.clip(xp.minimum(t_i, self.final_time) - t_1, 0.0, None)
            trapezoid = self.work + 0.5 * (self.power[-1] + power) * step
            self.work = xp.where(keep, trapezoid if work is None else work, self.work)
            moved = 0.5 * (xp.abs(self.last_control) + xp.abs(control_power)) * step
            self.abs_work = xp.where(keep, self.abs_work + moved, self.abs_work)
            lost = 0.5 * (xp.abs(self.last_loss) + xp.abs(loss)) * step
            self.abs_loss = xp.where(keep, self.abs_loss + lost, self.abs_loss)
            self.state_min = xp.where(keep[:, None], xp.minimum(self.state_min, state), self.state_min)
            self.state_max = xp.where(keep[:, None], xp.maximum(self.state_max, state), self.state_max)
            second = keep & (i >= 2)
            bend = xp.abs(state - 2 * self.states[-1] + self.states[-2])
            self.state_curvature = xp.where(second[:, None], xp.maximum(self.state_curvature, bend),
                                            self.state_curvature)
            if work is None:
                even = second & (i % 2 == 0)
                span = xp.clip(xp.minimum(t_i, self.final_time) - t_2, 0.0, None)
                coarse = self.work_coarse + 0.5 * (self.power[-2] + power) * span
                self.work_coarse = xp.where(even, coarse, self.work_coarse)
                error = xp.abs(self.work - coarse)  # the error of a first-order rule; 3x a second-order one
                self.quadrature = xp.where(even, xp.maximum(self.quadrature, error), self.quadrature)
        residual = xp.abs(energy - self.energy0 - self.work)
        self.residual_max = xp.where(keep, xp.maximum(self.residual_max, residual), self.residual_max)
        self.kinetic_max = xp.where(keep, xp.maximum(self.kinetic_max, kinetic), self.kinetic_max)
        self.potential_min = xp.where(keep, xp.minimum(self.potential_min, potential), self.potential_min)
        self.potential_max = xp.where(keep, xp.maximum(self.potential_max, potential), self.potential_max)
        self.last_control, self.last_loss = control_power, loss
        self.power = [self.power[-1], power]
        self.states = [self.states[-1], state]
        self.last_row = xp.where(keep, i, self.last_row)

    def columns(self) -> dict[str, np.ndarray]:
        """``energy_scale``, ``energy_residual``, ``energy_tolerance``, ``energy_omega``, ``energy_balance``."""
        spacing = float(np.min(np.diff(self.t))) if len(self.t) > 1 else 0.0
        duration = np.minimum(self.t[np.minimum(self.last_row, len(self.t) - 1)], self.final_time) - self.t[0]
        scale = np.maximum.reduce([self.kinetic_max, self.potential_max - self.potential_min, self.abs_work,
                                   self.abs_loss])
        half_range = 0.5 * (self.state_max - self.state_min)
        moving = half_range > 1e-12 * (1.0 + np.abs(self.state_max))
        rate_sq = np.where(moving, self.state_curvature / max(spacing, 1e-300) ** 2 / np.where(moving, half_range, 1.0),
                           0.0)
        omega = np.sqrt(np.max(rate_sq, axis=1)) if rate_sq.shape[1] else np.zeros(len(scale))
        # fewer than three samples show no curvature: the fastest rate they could hide is Nyquist's
        omega = np.where(self.last_row < 2, np.pi / max(spacing, 1e-300), omega)
        sim = self.sim
        if sim.integrator == "rk4":
            integrator = RK4_CONSTANT * (omega * duration) * (omega * sim.dt) ** 4
        else:
            integrator = SOLVE_IVP_MARGIN * sim.rtol * (1.0 + omega * duration)
        safe_scale = np.where(scale > 0, scale, 1.0)
        quadrature = self.quadrature / safe_scale
        tolerance = integrator + quadrature + ROUNDOFF * (1.0 + len(self.t))
        residual = np.where(scale > 0, self.residual_max / safe_scale, 0.0)
        return {"energy_scale": scale, "energy_residual": residual, "energy_tolerance": tolerance,
                "energy_omega": omega, "energy_balance": residual / tolerance}


def energy_check(over: str | None = None) -> dict:
    """The `check` claim of the work-energy balance, for a config's ``expect:`` (``over: all`` on sweeps)."""
    claim = {"kind": "check", "metric": "energy_balance", "op": "le", "value": 1.0,
             "claim": "Work-energy balance: |E(t) - E(0) - int q'.u dt + dissipation| within the RK4/quadrature "
                      "tolerance (energy_residual <= energy_tolerance)",
             "note": "physics, not the paper: E from the bodies' velocities and heights, independent of the plant's "
                     "mass matrix (pfnav/analysis/energy.py); a dropped or wrong term of the dynamics breaks it"}
    if over is not None:
        claim["over"] = over
    return claim
