"""A ring of distance sensors on the robot (attractor_dynamics section 3.1, eqs 18-20), batched.

Sensor i points at psi_i = phi + theta_i (fixed on the robot) and sees through a cone of full angle
dtheta. Its reading d_i is the distance from the robot's rim (radius R) to the closest obstacle point
along any ray of the cone, rays cast from the robot centre: reading = ray length - R, clipped at 0, and
``inf`` (no virtual obstacle) when nothing is hit within ``max_range``. This is the geometry of
:func:`pfnav.heading.fields.fig2_readings`, applied to the world's obstacles:

* circles (any motion): exact, the cone ray closest to the disc centre;
* other shapes: ``n_rays`` rays spread evenly over the cone, each sphere-traced on the signed distance.

Where the virtual obstacle sits (psi_i, eq 18; the paper: "the direction in which the obstacle lies"):
``virtual_direction="bearing"`` (default) puts it on the ray that gave the reading, i.e. the obstacle's
direction within the cone, fixed in the world while the robot turns; ``"axis"`` puts it on the sensor
axis phi + theta_i (robot-fixed). With "axis", a sensor's forcelet at the current heading is
-lambda_i theta_i exp(-theta_i^2 / 2 sigma_i^2) whatever the heading: the central sensor (theta = 0)
never pushes, and with one wide central cone the robot has no left/right information and drives into
the head-on obstacle (measured in the Fig-2 scene). In the Fig-2 snapshot (pole straight ahead) both
give psi_1 = phi, the setting of the Fig 3-6 analyses.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, NonNegativeFloat, PositiveFloat, PositiveInt

from pfnav.heading.fields import NLADParams, wrap_angle


class SensorRingSpec(BaseModel):
    """Robot radius and sensor layout (the paper gives neither; see pfnav/heading/PARAMETERS.md)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    robot_radius: NonNegativeFloat = 0.2  # m, R of eq 20
    angles_deg: tuple[float, ...] = (0.0, 90.0, 180.0, -90.0)  # sensor directions relative to the heading
    dtheta_deg: PositiveFloat = 88.75  # full sensitivity angle of each sensor (eq 20)
    max_range: PositiveFloat = Field(float("inf"), allow_inf_nan=True)  # m, beyond this a sensor reads nothing
    virtual_direction: Literal["bearing", "axis"] = "bearing"
    n_rays: PositiveInt = Field(15, description="rays per cone for non-circular shapes")
    trace_steps: PositiveInt = Field(48, description="sphere-tracing iterations per ray")

    @property
    def angles(self) -> np.ndarray:
        return np.deg2rad(np.asarray(self.angles_deg, dtype=float))

    @property
    def dtheta(self) -> float:
        return float(np.deg2rad(self.dtheta_deg))

    def nlad_params(self, beta1: float, beta2: float, lambda_t: float, periodic: str = "images") -> NLADParams:
        return NLADParams(beta1=beta1, beta2=beta2, lambda_t=lambda_t, dtheta=self.dtheta,
                          robot_radius=self.robot_radius, sensor_angles=tuple(self.angles), periodic=periodic)


def _circle_reading(p, axis, half, center, radius):
    """(ray length, ray angle) from centres p (B,1,2) to a disc, cone axes ``axis`` (B,n), half-angle half."""
    w = center - p
    dist = np.hypot(w[..., 0], w[..., 1])
    alpha = np.arctan2(w[..., 1], w[..., 0])
    delta = wrap_angle(alpha - axis)
    off = np.where(np.abs(delta) <= half, 0.0, delta - np.sign(delta) * half)  # centre vs closest ray
    disc = radius**2 - (dist * np.sin(off)) ** 2
    hit = (disc >= 0.0) & (np.cos(off) > 0.0)
    ray = np.where(hit, dist * np.cos(off) - np.sqrt(np.maximum(disc, 0.0)), np.inf)
    return np.where(dist <= radius, 0.0, ray), alpha - off


def _traced_reading(p, axis, half, obstacle, t, ring: SensorRingSpec, limit: float):
    """(minimum over n_rays sphere-traced rays of each cone, its ray angle); p (B,1,2), axis (B,n)."""
    offsets = np.linspace(-half, half, ring.n_rays) if ring.n_rays > 1 else np.zeros(1)
    angles = axis[..., None] + offsets  # (B, n, r)
    u = np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    origin = np.broadcast_to(p[..., None, :], u.shape)
    s = np.zeros(angles.shape)
    tol = 1e-6
    for _ in range(ring.trace_steps):
        sd = obstacle.signed_distance((origin + s[..., None] * u).reshape(-1, 2), t).reshape(s.shape)
        s = np.where(sd > tol, np.minimum(s + sd, limit), s)
    sd = obstacle.signed_distance((origin + s[..., None] * u).reshape(-1, 2), t).reshape(s.shape)
    length = np.where(sd <= 1e-3, s, np.inf)
    best = np.argmin(length, axis=-1)[..., None]
    return np.take_along_axis(length, best, -1)[..., 0], np.take_along_axis(angles, best, -1)[..., 0]


def cone_readings(position: np.ndarray, phi: np.ndarray, obstacles, t: float,
                  ring: SensorRingSpec) -> tuple[np.ndarray, np.ndarray]:
    """(psi (B, n), d (B, n)): virtual-obstacle directions (world frame) and readings (m, inf = nothing)."""
    from pfnav.obstacles.shapes import CircleSpec

    axis = np.asarray(phi, dtype=float)[:, None] + ring.angles  # (B, n)
    p = np.asarray(position, dtype=float)[:, None, :]
    half = ring.dtheta / 2.0
    limit = min(ring.max_range + ring.robot_radius, 1e3)
    ray, direction = np.full(axis.shape, np.inf), axis.copy()
    for obstacle in obstacles:
        if isinstance(obstacle.shape, CircleSpec):
            center = np.asarray(obstacle.shape.center) + obstacle.motion.offset(t)
            length, angle = _circle_reading(p, axis, half, center, obstacle.shape.radius)
        else:
            length, angle = _traced_reading(p, axis, half, obstacle, t, ring, limit)
        closer = length < ray
        ray, direction = np.where(closer, length, ray), np.where(closer, angle, direction)
    reading = np.maximum(ray - ring.robot_radius, 0.0)
    psi = direction if ring.virtual_direction == "bearing" else axis
    return psi, np.where(reading <= ring.max_range, reading, np.inf)
