"""An obstacle = a shape placed by a motion law (not registered: shapes and motions are)."""

from __future__ import annotations

import numpy as np


class Obstacle:
    def __init__(self, name: str, shape, motion):
        self.name = name
        self.shape = shape
        self.motion = motion

    def signed_distance(self, points: np.ndarray, t: float = 0.0) -> np.ndarray:
        return self.shape.signed_distance(points - self.motion.offset(t))

    def normal(self, points: np.ndarray, t: float = 0.0) -> np.ndarray:
        return self.shape.normal(points - self.motion.offset(t))
