"""What the harmonic steering terms (vector_potential eqs 4-9 and the damping u_d) share: the band spec,
the solved fields of one obstacle (through the solve-once-per-process cache of ``pfnav.fields``), and the
task-space evaluation of a batch of states.

All four terms (``harmonic_ppc``, ``harmonic_lac``, ``harmonic_clamp``, ``normal_damping``) act in the task
space (Cartesian for the polar arm) and are mapped to generalized forces with ``plant.to_generalized``
(J^T f). They carry the same ``band`` block, so in a config one YAML anchor gives all of them one key of
the field cache: a run (or a sweep worker) solves the fields once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydantic import BaseModel, ConfigDict, PositiveFloat, model_validator

from pfnav.control.base import TermSpec
from pfnav.fields.flowlines import BandFields, _bbox_of, cached_band_fields

Point = tuple[float, float]


class BandSpec(BaseModel):
    """The band A_delta around one obstacle and the data of its boundary-value problems (eqs 6-9)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    width: PositiveFloat  # delta: Gamma_delta = {sdf = width}
    spacing: PositiveFloat = 0.02  # grid step h of the finite-difference solves
    C: PositiveFloat = 1.0  # V1n = C on Gamma (eq 6), V1t = C on rho_r (eq 8)
    xi_r: Point | None = None  # a point of Gamma_T (eq 8's rho_r starts here)
    xi_n: Point | None = None  # a point of Gamma_o (rho_n; also the clamp's reference point)
    clamp_ends: tuple[Point, Point] | None = None  # the two ends of Gamma_o on Gamma (clamp of eq 7)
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
    """One obstacle's solved fields and the plant, evaluated for a batch of states."""

    fields: BandFields
    plant: object

    def kinematics(self, state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.plant.task_position(state), self.plant.task_velocity(state)

    def normal(self, position: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(V2n = V1n / C, outward unit normal Q_n, inside band)``, zero off the band."""
        v1n, q, inside = self.fields.normal.evaluate(position)
        v2n = np.where(inside, v1n / self.fields.C, 0.0)
        return v2n, np.where(inside[:, None], q, 0.0), inside

    def to_generalized(self, state: np.ndarray, force: np.ndarray) -> np.ndarray:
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
    if needs == "tangent" and band.xi_r is None:
        raise ValueError("the LAC needs band.xi_r and band.xi_n (eq 8)")
    if needs == "strength" and band.clamp_ends is None:
        raise ValueError("the clamp needs band.clamp_ends and band.xi_n (eq 7 with V2n = -1 on Gamma'_o)")
    shape = obstacle.shape
    fields = cached_band_fields(
        (shape.type, shape.model_dump_json()),  # hashable key that identifies the geometry
        band.width,
        band.spacing,
        band.C,
        band.xi_r,
        band.xi_n,
        band.clamp_ends,
        sdf=shape.signed_distance,
        obstacle_bbox=_bbox_of(shape),
    )
    return BandContext(fields, world.plant)


def alpha_1(a0: np.ndarray, a1: np.ndarray, normal_speed: np.ndarray) -> np.ndarray:
    """Eq 4's PPC gain alpha_1 = alpha_1'' + alpha_1'(q'_n): a constant a0 (holds the robot against u_g at
    rest) plus a1 |q'_n| (the normal-speed term, Example 1's eq 18 form (k/dx)|x'|)."""
    return a0 + a1 * np.abs(normal_speed)


class BandTermSpec(TermSpec):
    """Base of the four harmonic steering terms: they carry the same ``band`` block."""

    band: BandSpec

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
