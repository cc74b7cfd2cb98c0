"""A ring of distance sensors on the robot (attractor_dynamics section 3.1, eqs 18-20), batched.

Sensor i points at psi_i = phi + theta_i (fixed on the robot) and sees through a cone of full angle
dtheta. Its reading d_i is the distance from the robot's rim (radius R) to the closest obstacle point
along any ray of the cone, rays cast from the robot centre: reading = ray length - R, clipped at 0, and
``inf`` (no virtual obstacle) when nothing is hit within ``max_range``. This is the geometry of
:func:`pfnav.heading.fields.fig2_readings`, applied to the world's obstacles:

* circles (any motion): exact, the cone ray closest to the disc centre;
* other shapes: ``n_rays`` rays spread evenly over the cone, each sphere-traced on the signed distance.

Layout (the paper: "n low-level distance sensors"; neither n nor the cones are given): ``count`` sensors
spread evenly over ``arc_deg`` centred on the heading (360: a full ring, spacing 360/count, one sensor at 0;
less: a front arc from -arc/2 to +arc/2), or explicit ``angles_deg``. Default: 10 sensors, 36 deg apart,
cones of 54 deg (1.5 x the spacing, so every direction is seen by one or two sensors); choice and its
measured consequences in pfnav/heading/PARAMETERS.md.

Where the virtual obstacle sits (psi_i, eq 18: "each sensor i specifies a virtual obstacle in the
direction psi_i if an obstruction is detected in that direction"): ``virtual_direction="axis"`` (default,
eq 18 as printed) puts it on the sensor axis phi + theta_i (robot-fixed), so a sensor's forcelet at the
current heading is -lambda_i theta_i exp(-theta_i^2 / 2 sigma_i^2) whatever the heading and the central
sensor never pushes: the robot turns away once a side sensor sees the obstacle (this needs enough
sensors with overlapping cones; with one wide central cone the robot drives into a head-on obstacle).
``"bearing"`` (documented alternative) puts it on the cone ray that gave the reading, i.e. at the
obstacle's direction within the cone, fixed in the world while the robot turns. In the Fig-2 snapshot
(pole straight ahead, seen by the central sensor only) both give psi_1 = phi.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, NonNegativeFloat, PositiveFloat, PositiveInt

from pfnav.arrays import namespace
from pfnav.heading.fields import NLADParams, wrap_angle


class SensorRingSpec(BaseModel):
    """Robot radius and sensor layout (the paper gives neither; see pfnav/heading/PARAMETERS.md)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    robot_radius: NonNegativeFloat = 0.2  # m, R of eq 20
    count: PositiveInt = Field(10, description="number of sensors, spread evenly over arc_deg")
    arc_deg: float = Field(360.0, gt=0.0, le=360.0, description="360: a ring; less: a front arc")
    angles_deg: tuple[float, ...] | None = Field(None, description="explicit directions (replace count/arc)")
    dtheta_deg: PositiveFloat = Field(54.0, lt=180.0, description="full sensitivity angle of a sensor (eq 20)")
    cone_to_spacing: PositiveFloat | None = Field(None, description="if set, dtheta = this x the spacing of the "
                                                  "layout (replaces dtheta_deg; for sweeps over count)")
    max_range: PositiveFloat = Field(float("inf"), allow_inf_nan=True)  # m, beyond this a sensor reads nothing
    virtual_direction: Literal["bearing", "axis"] = "axis"
    n_rays: PositiveInt = Field(15, description="rays per cone for non-circular shapes")
    trace_steps: PositiveInt = Field(48, description="sphere-tracing iterations per ray")

    @property
    def directions_deg(self) -> np.ndarray:
        """Sensor directions relative to the heading, degrees."""
        if self.angles_deg is not None:
            return np.asarray(self.angles_deg, dtype=float)
        if self.arc_deg >= 360.0:
            return np.arange(self.count) * (360.0 / self.count)
        if self.count == 1:
            return np.zeros(1)
        return np.linspace(-self.arc_deg / 2, self.arc_deg / 2, self.count)

    @property
    def angles(self) -> np.ndarray:
        return np.deg2rad(self.directions_deg)

    @property
    def spacing_deg(self) -> float:
        """Angle between neighbouring sensors (the smallest gap of an explicit layout)."""
        d = np.sort(np.mod(self.directions_deg, 360.0))
        if len(d) < 2:
            return 360.0
        gaps = np.diff(np.concatenate([d, [d[0] + 360.0]])) if self.arc_deg >= 360.0 or self.angles_deg else np.diff(d)
        return float(np.min(gaps))

    @property
    def dtheta(self) -> float:
        if self.cone_to_spacing is not None:
            return float(np.deg2rad(min(self.cone_to_spacing * self.spacing_deg, 179.0)))
        return float(np.deg2rad(self.dtheta_deg))

    def nlad_params(self, beta1: float, beta2: float, lambda_t: float, periodic: str = "images") -> NLADParams:
        return NLADParams(beta1=beta1, beta2=beta2, lambda_t=lambda_t, dtheta=self.dtheta,
                          robot_radius=self.robot_radius, sensor_angles=tuple(self.angles), periodic=periodic,
                          virtual_direction=self.virtual_direction)


def _circle_reading(p, axis, half, center, radius):
    """(ray length, ray angle) from centres p (B,1,2) to a disc, cone axes ``axis`` (B,n), half-angle half."""
    xp = namespace(p, axis, center, radius)
    w = center - p
    dist = xp.hypot(w[..., 0], w[..., 1])
    alpha = xp.arctan2(w[..., 1], w[..., 0])
    delta = wrap_angle(alpha - axis)
    off = xp.where(xp.abs(delta) <= half, 0.0, delta - xp.sign(delta) * half)  # centre vs closest ray
    disc = radius**2 - (dist * xp.sin(off)) ** 2
    hit = (disc >= 0.0) & (xp.cos(off) > 0.0)
    ray = xp.where(hit, dist * xp.cos(off) - xp.sqrt(xp.maximum(disc, 0.0)), xp.inf)
    return xp.where(dist <= radius, 0.0, ray), alpha - off


def _traced_reading(p, axis, half, obstacle, t, ring: SensorRingSpec, limit: float):
    """(minimum over n_rays sphere-traced rays of each cone, its ray angle); p (B,1,2), axis (B,n).

    The ray points are laid out rays first, batch last ``(n, r, B, 2)`` for the signed distance, so that a
    geometry with per-point parameters (``(B, 2)`` centre) pairs each point's rays with its own obstacle."""
    xp = namespace(p, axis)
    offsets = np.linspace(-half, half, ring.n_rays) if ring.n_rays > 1 else np.zeros(1)
    angles = axis[..., None] + offsets  # (B, n, r)
    u = xp.stack([xp.cos(angles), xp.sin(angles)], axis=-1)
    origin = p[..., None, :]  # (B, 1, 1, 2)

    def distance(s):
        points = xp.moveaxis(origin + s[..., None] * u, 0, -2)  # (n, r, B, 2)
        return xp.moveaxis(obstacle.signed_distance(points, t), -1, 0)  # (B, n, r)

    s = xp.zeros(angles.shape)
    tol = 1e-6
    for _ in range(ring.trace_steps):
        sd = distance(s)
        s = xp.where(sd > tol, xp.minimum(s + sd, limit), s)
    length = xp.where(distance(s) <= 1e-3, s, xp.inf)
    best = xp.argmin(length, axis=-1)[..., None]
    return xp.take_along_axis(length, best, -1)[..., 0], xp.take_along_axis(angles, best, -1)[..., 0]


def cone_readings(position: np.ndarray, phi: np.ndarray, obstacles, t: float,
                  ring: SensorRingSpec) -> tuple[np.ndarray, np.ndarray]:
    """(psi (B, n), d (B, n)): virtual-obstacle directions (world frame) and readings (m, inf = nothing).

    Each obstacle is read with its built geometry and path (per-point parameters where a sweep draws them)."""
    from pfnav.obstacles.shapes import Disc

    xp = namespace(position, phi)
    axis = xp.asarray(phi, dtype=float)[:, None] + ring.angles  # (B, n)
    p = xp.asarray(position, dtype=float)[:, None, :]
    half = ring.dtheta / 2.0
    limit = min(ring.max_range + ring.robot_radius, 1e3)
    ray, direction = xp.full(axis.shape, xp.inf), axis
    for obstacle in obstacles:
        if isinstance(obstacle.geometry, Disc):  # exact; centre (B, 2) or (2,), radius (B,) or ()
            centre = obstacle.centre(t)[..., None, :]
            radius = namespace(obstacle.geometry.radius).asarray(obstacle.geometry.radius)[..., None]
            length, angle = _circle_reading(p, axis, half, centre, radius)
        else:
            length, angle = _traced_reading(p, axis, half, obstacle, t, ring, limit)
        closer = length < ray
        ray, direction = xp.where(closer, length, ray), xp.where(closer, angle, direction)
    reading = xp.maximum(ray - ring.robot_radius, 0.0)
    psi = direction if ring.virtual_direction == "bearing" else axis
    return psi, xp.where(reading <= ring.max_range, reading, xp.inf)
