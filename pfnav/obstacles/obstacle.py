"""An obstacle = a shape placed by a motion law (not registered: shapes and motions are).

``shape``/``motion`` are the specs (the representative point of a batch: figures and the obstacle-aware
terms that read a spec); ``geometry``/``path`` their built numerics with per-point parameters (a sweep chunk's
obstacles may differ point by point), which every distance, centre and velocity here uses.
"""

from __future__ import annotations

import numpy as np


class Obstacle:
    def __init__(self, name: str, shape, motion, geometry=None, path=None):
        self.name = name
        self.shape = shape
        self.motion = motion
        # a built geometry or path passed as the shape or motion (no spec to build) is used as it is
        self.geometry = geometry if geometry is not None else shape.build() if hasattr(shape, "build") else shape
        self.path = path if path is not None else motion.build() if hasattr(motion, "build") else motion

    def signed_distance(self, points: np.ndarray, t: float = 0.0) -> np.ndarray:
        return self.geometry.signed_distance(points - self.path.offset(t))

    def normal(self, points: np.ndarray, t: float = 0.0) -> np.ndarray:
        return self.geometry.normal(points - self.path.offset(t))

    def centre(self, t: float) -> np.ndarray:
        """The reference point at t: ``(B, 2)`` (or ``(2,)`` for an unbatched obstacle)."""
        return self.geometry.centre + self.path.offset(t)

    def velocity(self, t: float) -> np.ndarray:
        return self.path.velocity(t) + 0.0 * self.geometry.centre
