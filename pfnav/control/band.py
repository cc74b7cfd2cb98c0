"""What the harmonic steering terms (vector_potential eqs 4-9 and the damping u_d) share: the band spec,
the solved fields of one obstacle (through the solve-once-per-process cache of ``pfnav.fields``), and the
task-space evaluation of a batch of states.

All four terms (``harmonic_ppc``, ``harmonic_lac``, ``harmonic_clamp``, ``normal_damping``) act in the task
space (Cartesian for the polar arm) and are mapped to generalized forces with ``plant.to_generalized``
(J^T f). They carry the same ``band`` block, so in a config one YAML anchor gives all of them one key of
the field cache: a run (or a sweep worker) solves the fields once.

Only eq 6 (V1n, hence Q_n and V2n = V1n / C) is solved on the grid; it does not depend on the target. What
depends on the target (Gamma_T / Gamma_o, xi_r, xi_n: the LAC's direction and the clamp's extent) is given
per sweep point as arrays over the boundary's arc coordinate (:mod:`pfnav.fields.boundary`), derived from
the target and the band's model of u_g (:mod:`pfnav.control.partition`) unless ``xi_r``, ``xi_n`` and
``clamp_ends`` are given. So one sweep batch holds many targets with one field solve.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, PositiveFloat, model_validator

from pfnav.arrays import namespace
from pfnav.control.base import TermSpec
from pfnav.control.partition import Partition, goal_static_force, partition, path_clear
from pfnav.fields.boundary import BoundaryLoop, boundary_loop
from pfnav.fields.flowlines import BandFields, _bbox_of, cached_band_fields

Point = tuple[float, float]


class GoalModelSpec(BaseModel):
    """The steering terms' model of u_g (eq 3: "u_1 is dependent on u_g"): the goal PD's stiffness and
    space. Give the goal term's kp and space (tests/papers check that they agree)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    kp: PositiveFloat
    space: Literal["task", "joint"] = "task"


class BandSpec(BaseModel):
    """The band A_delta around one obstacle and the data of its boundary-value problems (eqs 6-9)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    width: PositiveFloat  # delta: Gamma_delta = {sdf = width}
    spacing: PositiveFloat = 0.02  # grid step h of the finite-difference solves
    C: PositiveFloat = 1.0  # V1n = C on Gamma (eq 6), V1t = C on rho_r (eq 8)
    xi_r: Point | None = None  # a point of Gamma_T (eq 8's rho_r starts here); None: derived from u_g
    xi_n: Point | None = None  # a point of Gamma_o (rho_n; also the clamp's reference point); None: derived
    clamp_ends: tuple[Point, Point] | None = None  # the two ends of Gamma_o on Gamma (clamp of eq 7); None: derived
    u_g: GoalModelSpec | None = None  # the model of u_g the derivation (and the LAC's dominance) uses
    ramp: PositiveFloat = 0.05  # derived clamp: ramp of its weight at the ends of Gamma_o [m of arc]
    obstacle: str | None = None  # the obstacle's name; None: the world must hold exactly one obstacle

    @model_validator(mode="after")
    def _pairs(self):
        if (self.xi_r is None) != (self.xi_n is None):
            raise ValueError("band: give both xi_r and xi_n (the LAC's flow lines of eq 8) or neither")
        if self.clamp_ends is not None and self.xi_n is None:
            raise ValueError("band: the clamp (clamp_ends) needs xi_n, a point of the trapping part Gamma_o")
        if self.spacing > self.width / 4:
            raise ValueError(f"band: spacing {self.spacing} must be <= width/4 = {self.width / 4:g} (>= 4 cells)")
        return self


@dataclass
class BandContext:
    """One obstacle's solved fields, its boundary loop and per-point partition, and the plant, evaluated for
    a batch of states. The per-step methods are written against the array namespace (:mod:`pfnav.arrays`):
    numpy eagerly, jax.numpy inside the compiled engine. ``goal_configuration`` is the goal in the joint
    space of a joint-space u_g model (``(B, m)``, computed once at build time)."""

    fields: BandFields
    plant: object
    shape: object = None
    loop: BoundaryLoop | None = None
    parts: Partition | None = None
    goal: np.ndarray | None = None
    u_g: GoalModelSpec | None = None
    goal_configuration: np.ndarray | None = None

    def sample(self, position):
        """Each row's nearest boundary sample ``(B,)``."""
        return self.loop.index(self.shape, position)

    def _per_sample(self, table, position):
        """``table[b, sample(position[b])]`` for a per-point table ``(B, K)``."""
        xp = namespace(position)
        return xp.take_along_axis(xp.asarray(table), self.sample(position)[:, None], axis=1)[:, 0]

    def tangent(self, position, qn):
        """The LAC's unit vector: Q_n turned by +90 deg (counter-clockwise) or -90 deg per the partition."""
        xp = namespace(position, qn)
        sign = self._per_sample(self.parts.direction, position)
        return sign[:, None] * xp.stack([-qn[:, 1], qn[:, 0]], axis=1)

    def clamp_weight(self, position):
        return self._per_sample(self.parts.clamp, position)

    def goal_force(self, state):
        """u_g's stiffness force in the task space, -kp (x - x_d) or J^-T (-kp (q - q_d)), ``(B, d)``."""
        xp = namespace(state)
        plant, kp = self.plant, self.u_g.kp
        if self.u_g.space == "task":
            return -kp * (plant.task_position(state) - self.goal)
        m = plant.n_controls
        error = state[:, :m] - self.goal_configuration
        jacobian_t = xp.swapaxes(plant.jacobian(state), 1, 2)
        return xp.linalg.solve(jacobian_t, -kp * error[..., None])[..., 0]

    def kinematics(self, state):
        return self.plant.task_position(state), self.plant.task_velocity(state)

    def normal(self, position):
        """``(V2n = V1n / C, outward unit normal Q_n, inside band)``, zero off the band."""
        xp = namespace(position)
        v1n, q, inside = self.fields.normal.evaluate(position)
        v2n = xp.where(inside, v1n / self.fields.C, 0.0)
        return v2n, xp.where(inside[:, None], q, 0.0), inside

    def to_generalized(self, state, force):
        return self.plant.to_generalized(state, force)


def band_context(band: BandSpec, world, needs: str = "") -> BandContext:
    """Solve (or fetch from the cache) the fields of ``band.obstacle`` in ``world``. ``needs`` is
    "tangent" or "strength" for terms that need eq 8's field or the clamped eq 7."""
    obstacles = list(world.obstacles)
    if band.obstacle is not None:
        obstacles = [o for o in obstacles if o.name == band.obstacle]
        if not obstacles:
            names = [o.name for o in world.obstacles]
            raise ValueError(f"band.obstacle {band.obstacle!r} names no obstacle; obstacles: {names}")
    if len(obstacles) != 1:
        raise ValueError(f"a harmonic band term needs one obstacle (set band.obstacle), found {len(obstacles)}")
    obstacle = obstacles[0]
    if getattr(obstacle.motion, "type", "static") != "static":
        raise ValueError("harmonic band fields are solved once for a static obstacle; this one moves")
    if needs == "dominance" and band.u_g is None:
        raise ValueError("the LAC's `dominate` needs band.u_g ({kp, space}), the goal control it works against")
    if needs == "tangent" and band.xi_r is None and band.u_g is None:
        raise ValueError("the LAC needs band.xi_r and band.xi_n (eq 8), or band.u_g ({kp, space}) to derive them")
    if needs == "strength" and band.clamp_ends is None and band.u_g is None:
        raise ValueError("the clamp needs band.clamp_ends and band.xi_n, or band.u_g ({kp, space}) to derive "
                         "Gamma_o from")
    shape = obstacle.shape
    key = (shape.type, shape.model_dump_json())  # hashable key that identifies the geometry
    fields = cached_band_fields(key, band.width, band.spacing, band.C, sdf=shape.signed_distance,
                                obstacle_bbox=_bbox_of(shape))
    loop = cached_loop(key, shape, 0.5 * band.width, band.spacing / 2)
    goal = np.asarray(world.goal, dtype=float)
    parts = None
    if band.xi_r is not None or band.u_g is not None:  # the same band, loop and goals: one partition per build
        shared = ("band_partition", id(loop), band.model_dump_json())
        if shared not in world.shared:
            world.shared[shared] = band_partition(band, loop, world.plant, shape, goal)
        parts = world.shared[shared]
    goal_configuration = None
    if band.u_g is not None and band.u_g.space == "joint":
        goal_configuration = world.plant.configuration_from_task(goal)
    return BandContext(fields, world.plant, shape, loop, parts, goal, band.u_g, goal_configuration)


_LOOPS: dict = {}


def cached_loop(key, shape, level: float, spacing: float) -> BoundaryLoop:
    """:func:`boundary_loop`, once per process per geometry."""
    full = (key, float(level), float(spacing))
    if full not in _LOOPS:
        _LOOPS[full] = boundary_loop(shape, level, spacing)
    return _LOOPS[full]


def band_partition(band: BandSpec, loop: BoundaryLoop, plant, shape, goal: np.ndarray) -> Partition:
    """The partition of every row: given (xi_r, xi_n, clamp_ends) or derived from u_g and the row's goal."""
    B, K = len(goal), loop.size
    if band.xi_r is None:
        points = np.broadcast_to(loop.points, (B, K, 2))
        force, potential = goal_static_force(plant, points, goal, band.u_g.space)
        clear = path_clear(plant, shape, points, goal, band.u_g.space)
        return partition(loop, force, potential, goal, clear, band.ramp)
    k = np.arange(K)
    r, n = loop.nearest(band.xi_r), loop.nearest(band.xi_n)
    direction = np.where((k - n) % K < (r - n) % K, 1, -1)
    direction[n] = 1
    trapping = np.zeros(K, dtype=bool)
    if band.clamp_ends is not None:
        a, b = sorted(loop.nearest(e) for e in band.clamp_ends)
        inner = (k >= a) & (k <= b)
        trapping = inner if inner[n] else ~inner | (k == a) | (k == b)
    rows = np.zeros(B, dtype=int)
    return Partition(np.broadcast_to(~trapping, (B, K)), np.broadcast_to(direction, (B, K)),
                     np.broadcast_to(trapping.astype(float), (B, K)), rows + r, rows + n, rows + n)


def alpha_1(a0, a1, normal_speed):
    """Eq 4's PPC gain alpha_1 = alpha_1'' + alpha_1'(q'_n): a constant a0 (holds the robot against u_g at
    rest) plus a1 |q'_n| (the normal-speed term, Example 1's eq 18 form (k/dx)|x'|)."""
    return a0 + a1 * namespace(normal_speed).abs(normal_speed)


class BandTermSpec(TermSpec):
    """Base of the four harmonic steering terms: they carry the same ``band`` block."""

    band: BandSpec

    # shared by the four terms; each adds its own (issue 18)
    ablations = {"band_doubled": "this term's band A_delta twice as wide (delta -> 2 delta in eqs 6-9; with "
                                 "one band term, e.g. Fig 7's PPC, every band of the run)"}

    def effective_band(self) -> BandSpec:
        """The band the term is built on: ``band``, or twice as wide under the ``band_doubled`` ablation."""
        if self.ablated("band_doubled"):
            return self.band.model_copy(update={"width": 2.0 * self.band.width})
        return self.band

    @classmethod
    def example(cls):
        """For the component test's world: a band around a disc of radius 0.3 at the origin."""
        band = {"width": 0.3, "spacing": 0.05, "xi_r": (0.0, -0.3), "xi_n": (0.0, 0.3),
                "clamp_ends": ((-0.2, 0.2236), (0.2, 0.2236))}
        return cls(band=band)

    @classmethod
    def example_plant(cls):
        from pfnav.plants.point_mass_2d import PointMass2DSpec

        return PointMass2DSpec()
