"""Sliding-mode gradient tracking of the time-varying harmonic dipole field (harmonic_smc, Ferrara & Rubagotti).

Reference (eqs 7-8, :mod:`pfnav.control.gradient_reference`) from the field E of each obstacle
(eq 18 with the collision-cone radius of eqs 14-17, 19-20, :mod:`pfnav.fields.harmonic_dipole`), blended over
the obstacles by the algorithm of section VI (:mod:`pfnav.fields.obstacle_blend`). Then
    s_t = vC - vd                       (eq 10)
    s_r = c phi_e + phi_e',  phi_e = phi - phi_d, wrapped to [-pi, pi)   (eq 11)
    tau_t = -tau_t~ sign(s_t),  tau_r = -tau_r~ sign(s_r)              (eqs 12-13)
phi_e' = omega - phi_d', with phi_d' the rate of phi_d along the motion *on the current branch of the
field*: a central difference over +-fd_step in time, moving the robot along its velocity and the obstacles
along their motion laws, with the radius branches (R~ = R / grown / Rbar, eqs 19-20) and the nearest obstacle
of section VI held at their values at t (the robot's velocity in the collision cone is held fixed: its rate
would need the control itself). Where a branch switches (V_r changes sign, R~ saturates, the nearest
obstacle changes) phi_d jumps; phi_d' has no spike there (a difference across the jump would give one of
~jump / 2e-4 s), so s_r jumps by c times the jump of phi_e and the sign law steers it back (the paper:
"the sliding variable sr tends to diverge instantaneously, but ... tau_r is again capable of steering sr
to zero").

Terminal mode (``terminal: true``; not in the paper, which says the robot "reaches the goal point in finite
time and then it stops"): the printed law does not stop a unicycle at a point (eq 8's approach term alone
leaves the heading loop chasing a goal direction that turns ever faster; with ``terminal: false`` it keeps
circling the goal). Inside ``terminal_radius`` of the goal (well inside the safe zone of eq 27, where no
obstacle may be) the term keeps eqs 10-13 with a reference that lets the robot stop:
    phi_d = the direction of the line robot-goal nearest the heading (forward or reversing),
    vd = sign(e) sqrt(2 a_T |e|), e = (p_G - p) . (cos phi, sin phi) the distance to the goal along the heading,
    a_T = terminal_accel < (tau_t~ - N_t+)/m+ so that the braking reference is one the torque can follow,
and within ``hold_radius`` (where the goal direction is undefined) phi_d' = 0 and phi_e = 0 (hold the
heading). So at the goal vd = 0, s_t = vC and s_r = omega: the sign law holds the robot at rest there.

The controller knows only the obstacles' centres (the shape's reference point: a circle's or rectangle's
centre, a polygon's vertex mean) and their velocities, as in the paper (x_O, y_O, v_Ox, v_Oy of Fig 3).
``boundary_layer`` > 0 replaces sign(s) by clip(s / boundary_layer, -1, 1); the paper's law (0) is default.
"""

from __future__ import annotations

from typing import ClassVar, Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat, model_validator

from pfnav.arrays import namespace
from pfnav.control.base import Term, TermSpec
from pfnav.control.gradient_reference import desired_heading, speed_profiles, wrap_angle
from pfnav.fields.harmonic_dipole import DipoleLaw, time_varying_field
from pfnav.fields.obstacle_blend import blend, nearest_obstacle
from pfnav.registry import register


def shape_centre(shape) -> np.ndarray:
    """The obstacle centre the dipole is placed at (t = 0): the shape's reference point."""
    return np.asarray(shape.build().centre, dtype=float)


@register("term", "harmonic_smc")
class HarmonicSMCSpec(TermSpec):
    """Sliding-mode tracking (eqs 10-13) of a collision-cone harmonic dipole field (eqs 7-8, 14-20, sec VI)."""

    type: Literal["harmonic_smc"] = "harmonic_smc"
    ablations = {
        "no_radius_gradient": "E2 of eq 26 off: the anti-gradient of eq 18 without the term through R~(r)",
        "e2_sign": "E2 of eq 26 with the opposite sign",
        "rho1_fixed": "rho1 = R/(R + D) at the base radius R instead of R~/(R~ + D) (eq 18): the dipole's "
                      "strength does not follow the collision cone (obstacle 1: the constant 1/7)",
        "cone_reversed": "the collision-cone test reversed: R~ grows when V_r > 0 (eqs 19-20 swapped)",
        "no_beta": "R~ = R + h/r: beta = |V_theta|/|V| of eq 19 (the trend to collide) dropped",
        "obstacle_sign": "the obstacle's part of eq 18 with the opposite sign (the obstacle attracts)",
        "no_phi_d_rate": "s_r = c phi_e + omega: eq 11's phi_e' without its -phi_d' term",
        "phi_e_sign": "phi_e = phi_d - phi (eq 11 with the error's sign reversed)",
        "tau_t_sign": "tau_t = +tau_t~ sign(s_t) (eq 12's sign reversed)",
        "tau_r_sign": "tau_r = +tau_r~ sign(s_r) (eq 13's sign reversed)",
        "no_ramp": "vd = min(v0, sqrt(2 a0 zeta)): eq 8 without the start ramp a0 t",
        "no_approach": "vd = min(a0 t, v0): eq 8 without the goal approach sqrt(2 a0 zeta)",
        "no_blend": "section VI's blend off: the nearest obstacle's field alone (Delta_d-bar = 0, the hard "
                    "switching the paper rejects)",
    }
    a0: PositiveFloat = Field(0.2, description="maximum acceleration of vd [m/s^2] (eq 8)")
    v0: PositiveFloat = Field(1.0, description="cruise speed [m/s] (eq 8)")
    c: PositiveFloat = Field(1.0, description="s_r = c phi_e + phi_e' (eq 11) [1/s]")
    tau_t: PositiveFloat = Field(2.5, description="tau_t~ [N] (eq 12)")
    tau_r: PositiveFloat = Field(10.0, description="tau_r~ [N m] (eq 13)")
    R: PositiveFloat = Field(1.0, description="security radius R [m] (eqs 18-20)")
    R_max: PositiveFloat = Field(20.0, description="maximum security radius Rbar [m] (eq 19)")
    h: PositiveFloat = Field(2.0, description="collision-cone gain h (eq 19)")
    delta_d: NonNegativeFloat = Field(1.0, description="tolerance Delta_d-bar [m] of the blending (sec VI)")
    collision_cone: bool = Field(True, description="False: R~ = R always (the static dipole of section III)")
    radius_gradient: bool = Field(True, description="include E2 (eq 26), the gradient through R~(r)")
    relative_speed_floor: NonNegativeFloat = Field(
        0.05, description="beta's 0/0 guard [m/s]: below this relative speed R~ = R (no trend to collide)")
    obstacles: list[str] | None = Field(None, description="obstacles in the field (default: all)")
    boundary_layer: NonNegativeFloat = Field(0.0, description="0: sign(s) (paper); > 0: saturation width")
    fd_step: PositiveFloat = Field(1e-4, description="time step [s] of the central difference for phi_d'")
    terminal: bool = Field(True, description="terminal mode near the goal (not in the paper: the printed law "
                           "does not stop); False: the printed law everywhere")
    terminal_radius: PositiveFloat = Field(0.5, description="goal distance [m] inside which the terminal mode acts")
    terminal_accel: PositiveFloat = Field(0.1, description="a_T [m/s^2] of the terminal braking reference")
    hold_radius: PositiveFloat = Field(0.01, description="goal distance [m] inside which the heading is held")

    @model_validator(mode="after")
    def _radii(self):
        if self.R_max <= self.R:
            raise ValueError(f"harmonic_smc: R_max (Rbar = {self.R_max}) must exceed R ({self.R})")
        if self.hold_radius >= self.terminal_radius:
            raise ValueError(f"harmonic_smc: hold_radius ({self.hold_radius}) must be below terminal_radius "
                             f"({self.terminal_radius})")
        return self

    # The component tests' world has a disc at the origin: a goal there too cancels the dipole (D = 0, rho1 = 1,
    # E = 0 up to rounding, phi_d of eq 7 undefined), so the example's goal is away from it.
    example_goal: ClassVar[tuple[float, float]] = (-1.0, -1.0)

    @classmethod
    def example_plant(cls):
        from pfnav.plants.unicycle_dynamic import UnicycleDynamicSpec

        return UnicycleDynamicSpec()

    def build(self, batch=None, world=None) -> HarmonicSMC:
        return HarmonicSMC(self, world)

    @property
    def law(self) -> DipoleLaw:
        """Eqs 18-20 as this term evaluates them (its flags, beta's guard and its ablations)."""
        return DipoleLaw(R=self.R, R_max=self.R_max, h=self.h, collision_cone=self.collision_cone,
                         radius_gradient=self.radius_gradient and not self.ablated("no_radius_gradient"),
                         speed_floor=self.relative_speed_floor, rho1_fixed=self.ablated("rho1_fixed"),
                         cone_reversed=self.ablated("cone_reversed"), e2_sign=self.ablated("e2_sign"),
                         no_beta=self.ablated("no_beta"), obstacle_sign=self.ablated("obstacle_sign"))


class HarmonicSMC(Term):
    def __init__(self, spec: HarmonicSMCSpec, world):
        self.spec = spec
        self.name = spec.label
        self.plant = world.plant
        missing = [n for n in ("x", "y", "phi", "vC", "omega") if n not in self.plant.state_names]
        if missing:
            raise ValueError(f"harmonic_smc needs a unicycle plant with states x, y, phi, vC, omega; no {missing}")
        self.index = {n: self.plant.state_names.index(n) for n in ("phi", "vC", "omega")}
        self.goal = np.asarray(world.goal, dtype=float)
        chosen = spec.obstacles
        self.obstacles = [o for o in world.obstacles if chosen is None or o.name in chosen]
        unknown = sorted(set(chosen or []) - {o.name for o in world.obstacles})
        if unknown:
            raise ValueError(f"harmonic_smc: unknown obstacles {unknown}; the world has "
                             f"{[o.name for o in world.obstacles]}")
        self.obstacle_names = [o.name for o in self.obstacles]
        self.law = spec.law

    def obstacle_centres(self, t: float) -> np.ndarray:
        """Centres of the field's obstacles at t, ``(B, n, 2)`` (``B`` = 1 where no obstacle varies by point)."""
        centres = [o.centre(t) for o in self.obstacles]
        xp = namespace(t, *centres)
        return xp.stack(xp.broadcast_arrays(*[xp.atleast_2d(c) for c in centres]), axis=-2)

    def obstacle_states(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Centres and velocities of the field's obstacles at t: ``(B, n, 2)`` each."""
        velocities = [o.velocity(t) for o in self.obstacles]
        xp = namespace(t, *velocities)
        velocities = xp.stack(xp.broadcast_arrays(*[xp.atleast_2d(v) for v in velocities]), axis=-2)
        return self.obstacle_centres(t), velocities

    def field(self, times, position, robot_velocity, branch=None):
        """Blended E ``(K, B, 2)`` at K times ``times`` for positions ``(K, B, 2)``, its diagnostics
        ``(K, B, n)`` and the branch it was evaluated on (the radius branches and the nearest obstacle, from
        the first time unless ``branch`` is given)."""
        s = self.spec
        xp = namespace(position, robot_velocity, *times)
        if not self.obstacles:
            to_goal = position - self.goal
            return -to_goal / xp.sum(to_goal**2, axis=-1, keepdims=True), {}, None
        centres = xp.stack([self.obstacle_centres(t) for t in times])  # (K, B, n, 2)
        velocities = self.obstacle_states(times[0])[1][None]  # (1, B, n, 2)
        E, info = time_varying_field(position[:, :, None], robot_velocity[:, :, None], self.goal[None, :, None],
                                     centres, velocities, self.law, branch="first" if branch is None else branch[:2])
        nearest = nearest_obstacle(info["d"][:1]) if branch is None else branch[2]
        chosen, mu = blend(E, info["d"], 0.0 if s.ablated("no_blend") else s.delta_d, nearest)
        info["mu"] = mu
        return chosen, info, (info["approaching"][:1], info["grown"][:1], nearest)

    def evaluate(self, t: float, state: np.ndarray) -> dict:
        """Everything the law computes at (t, state): references, sliding variables, controls, field data."""
        s = self.spec
        xp = namespace(t, state)
        eps = s.fd_step
        position = self.plant.task_position(state)
        velocity = self.plant.task_velocity(state)
        # One pass over (t, t - eps, t + eps), every branch taken from t.
        stacked = xp.stack([position, position - eps * velocity, position + eps * velocity])
        E, info, branch = self.field((t, t - eps, t + eps), stacked, xp.broadcast_to(velocity, stacked.shape))
        phi_d, before, after = desired_heading(E)
        phi_d_rate = wrap_angle(after - before) / (2 * eps)
        phi = state[:, self.index["phi"]]
        omega = state[:, self.index["omega"]]
        v = state[:, self.index["vC"]]
        zeta = xp.linalg.norm(position - self.goal, axis=1)
        ramp, cruise, approach = speed_profiles(t, zeta, s.a0, s.v0)
        vd = xp.minimum(xp.minimum(np.inf if s.ablated("no_ramp") else ramp, cruise),
                        np.inf if s.ablated("no_approach") else approach)  # eq 8
        terminal = xp.zeros(zeta.shape, dtype=bool)
        if s.terminal:
            terminal = zeta < s.terminal_radius
            phi_d, phi_d_rate, vd = self._terminal_reference(terminal, zeta, position, velocity, phi, phi_d,
                                                             phi_d_rate, vd)
        phi_e = wrap_angle(phi_d - phi) if s.ablated("phi_e_sign") else wrap_angle(phi - phi_d)
        s_t = v - vd  # eq 10
        s_r = s.c * phi_e + (omega - (0.0 if s.ablated("no_phi_d_rate") else phi_d_rate))  # eq 11
        tau_t = (1.0 if s.ablated("tau_t_sign") else -1.0) * s.tau_t * self._switch(s_t)  # eq 12
        tau_r = (1.0 if s.ablated("tau_r_sign") else -1.0) * s.tau_r * self._switch(s_r)  # eq 13
        out = {"zeta": zeta, "v_ramp": ramp, "v_cruise": cruise, "v_approach": approach, "vd": vd,
               "phi_d": phi_d, "phi_d_rate": phi_d_rate, "phi_e": phi_e, "s_t": s_t, "s_r": s_r,
               "tau_t": tau_t, "tau_r": tau_r, "terminal": terminal.astype(float)}
        if branch is not None:
            out["nearest"] = branch[2][0].astype(float)
        for key, values in info.items():
            if key in ("approaching", "grown"):
                continue
            for j, name in enumerate(self.obstacle_names):
                out[f"{key}_{name}"] = values[0, :, j]
        if branch is not None:  # the radius branch of each obstacle: 0 R~ = R, 1 grown, 2 saturated at Rbar
            approaching, grown = info["approaching"][0], info["grown"][0]
            for j, name in enumerate(self.obstacle_names):
                out[f"branch_{name}"] = xp.where(grown[:, j], 1.0, xp.where(approaching[:, j], 2.0, 0.0))
        return out

    def _terminal_reference(self, terminal, zeta, position, velocity, phi, phi_d, phi_d_rate, vd):
        """The terminal mode's (phi_d, phi_d', vd) where ``terminal`` (see the module docstring)."""
        s = self.spec
        xp = namespace(position, phi)
        to_goal = self.goal - position
        goal_direction = xp.arctan2(to_goal[:, 1], to_goal[:, 0])
        along = to_goal[:, 0] * xp.cos(phi) + to_goal[:, 1] * xp.sin(phi)  # e: distance to the goal along phi
        forward = along >= 0
        line = xp.where(forward, goal_direction, wrap_angle(goal_direction + np.pi))
        with np.errstate(all="ignore"):  # d/dt atan2(p_G - p) = ((p_G - p) x (-p')) / zeta^2
            line_rate = (to_goal[:, 1] * velocity[:, 0] - to_goal[:, 0] * velocity[:, 1]) / zeta**2
        hold = zeta < s.hold_radius
        line = xp.where(hold, phi, line)
        line_rate = xp.where(hold, 0.0, line_rate)
        braking = xp.sign(along) * xp.sqrt(2 * s.terminal_accel * xp.abs(along))
        return (xp.where(terminal, line, phi_d), xp.where(terminal, line_rate, phi_d_rate),
                xp.where(terminal, braking, vd))

    def _switch(self, s: np.ndarray) -> np.ndarray:
        xp = namespace(s)
        width = self.spec.boundary_layer
        return xp.sign(s) if width == 0 else xp.clip(s / width, -1.0, 1.0)

    def __call__(self, t: float, state: np.ndarray) -> np.ndarray:
        out = self.evaluate(t, state)
        xp = namespace(state, out["tau_t"])
        torques, zero = {"tau_t": out["tau_t"], "tau_r": out["tau_r"]}, xp.zeros(state.shape[0])
        return xp.stack([torques.get(name, zero) for name in self.plant.control_names], axis=1)
