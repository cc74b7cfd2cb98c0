"""Shakiness of a planar path over the motion only (vector_potential Fig 9, issue 19 item 4).

``path_jitter`` (pfnav/analysis/metrics.py) is the RMS of the path's normal acceleration over the whole run,
so the time at rest after arrival dilutes it and it depends on the horizon. Here the same normal
acceleration a_n = |a - (a . v^) v^| is averaged over the samples where the task point moves
(speed >= ``min_speed``), the rest excluded:

    motion.jitter   = sqrt(mean of a_n^2 over the moving samples)            [m/s^2]
    motion.time     = time spent moving                                      [s]
    motion.normal_impulse = integral of a_n dt over the run (rest adds 0)   [m/s]

Once the robot rests, neither measure changes with the horizon.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, PositiveFloat

from pfnav.analysis.base import AnalysisSpec
from pfnav.registry import register


def motion_shake(t: np.ndarray, path: np.ndarray, min_speed: float) -> dict:
    """The motion-only shakiness of a path ``(T, d)`` sampled at ``t`` (see the module docstring)."""
    velocity = np.gradient(path, t, axis=0)
    acceleration = np.gradient(velocity, t, axis=0)
    speed = np.linalg.norm(velocity, axis=1)
    moving = speed >= min_speed
    unit = velocity / np.where(speed > 0, speed, 1.0)[:, None]
    normal = acceleration - np.sum(acceleration * unit, axis=1)[:, None] * unit
    a_n = np.where(moving, np.linalg.norm(normal, axis=1), 0.0)
    dt = np.gradient(t)
    return {"jitter": float(np.sqrt(np.mean(a_n[moving] ** 2))) if moving.any() else 0.0,
            "time": float(np.sum(dt[moving])), "normal_impulse": float(np.sum(a_n * dt)),
            "min_speed": float(min_speed)}


@register("analysis", "motion_metrics")
class MotionMetricsSpec(AnalysisSpec):
    """Simulate, then add horizon-independent shakiness metrics of the task path (``motion.*``)."""

    type: Literal["motion_metrics"] = "motion_metrics"
    min_speed: PositiveFloat = Field(0.01, description="speed [m/s] below which a sample counts as at rest")

    def execute(self, spec, run_dir: Path) -> dict:

        system, result, metrics = self.simulate_run(spec, run_dir)
        rows = result.rows(0)
        path = system.plant.task_position(result.states[rows, 0])
        if path.shape[1] != 2:
            raise ValueError("motion_metrics: needs a planar task space")
        metrics["motion"] = motion_shake(result.t[rows], path, self.min_speed)
        return metrics
