"""The result of simulating one batch: sampled states, control terms, boundary distances, status."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Result:
    t: np.ndarray  # (T,)
    states: np.ndarray  # (T, B, n)
    outputs: np.ndarray  # (T, B, k) extra logged outputs
    task_position: np.ndarray  # (T, B, d)
    term_controls: dict[str, np.ndarray]  # name -> (T, B, m)
    total_control: np.ndarray  # (T, B, m)
    constraint_margins: dict[str, np.ndarray]  # name -> (T, B)
    obstacle_distances: dict[str, np.ndarray]  # name -> (T, B)
    goal: np.ndarray  # (B, d)
    goal_tolerance: float
    final_time: np.ndarray  # (B,)
    status: list[str]  # "ok" | "failed" per point
    errors: list[str]
    state_names: tuple[str, ...]
    output_names: tuple[str, ...]
    control_names: tuple[str, ...]

    @property
    def batch_size(self) -> int:
        return self.states.shape[1]

    def rows(self, b: int) -> slice:
        """Samples of point ``b`` up to the first sample at or after its final time.

        A point that stopped early (goal reached, non-finite state) is frozen, so that last sample holds its
        final state; later samples are dropped."""
        first_after = int(np.searchsorted(self.t, self.final_time[b] - 1e-12, side="left"))
        return slice(0, min(first_after + 1, len(self.t)))

    def columns(self) -> list[str]:
        """CSV columns: t, states, extra outputs, each term ``u_<term>``, then the total."""
        single = len(self.control_names) == 1
        names = ["t", *self.state_names, *self.output_names]
        for term in self.term_controls:
            names += [f"u_{term}"] if single else [f"u_{term}_{c}" for c in self.control_names]
        names += ["u"] if single else [f"u_{c}" for c in self.control_names]
        return names

    def table(self, b: int) -> np.ndarray:
        """The timeseries of point ``b`` as a (T_b, columns) array, in :meth:`columns` order."""
        rows = self.rows(b)
        parts = [self.t[rows, None], self.states[rows, b], self.outputs[rows, b]]
        parts += [control[rows, b] for control in self.term_controls.values()]
        parts.append(self.total_control[rows, b])
        return np.concatenate(parts, axis=1)
