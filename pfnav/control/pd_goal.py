"""PD goal control u_g (vector_potential eq 16 and Example 2's joint PD)."""

from __future__ import annotations

from typing import Literal

from pydantic import NonNegativeFloat

from pfnav.control.base import Term, TermSpec, World
from pfnav.registry import register


@register("term", "pd_goal")
class PDGoalSpec(TermSpec):
    """PD goal control u_g = -kp (q - q_goal) - kd q' in task or joint space (vector_potential eq 16)."""

    type: Literal["pd_goal"] = "pd_goal"
    kp: NonNegativeFloat = 1.0
    kd: NonNegativeFloat = 2.0
    space: Literal["task", "joint"] = "task"

    batch_fields = ("kp", "kd")

    def build(self, batch=None, world: World | None = None) -> PDGoal:
        return PDGoal(self.label, self.stacked(batch, "kp"), self.stacked(batch, "kd"), self.space, world)


class PDGoal(Term):
    def __init__(self, name, kp, kd, space, world: World):
        self.name = name
        self.kp = kp[:, None]
        self.kd = kd[:, None]
        self.minus_kp = -self.kp  # -kp * e with the negation hoisted (the same floating-point result)
        self.space = space
        self.plant = world.plant
        self.goal = world.goal
        if space == "joint":
            self.goal_configuration = self.plant.configuration_from_task(self.goal)

    def __call__(self, t, state):
        plant = self.plant
        if self.space == "task":
            error = plant.task_position(state) - self.goal
            force = self.minus_kp * error - self.kd * plant.task_velocity(state)
            return plant.to_generalized(state, force)
        m = plant.n_controls
        error = state[:, :m] - self.goal_configuration
        return self.minus_kp * error - self.kd * state[:, m : 2 * m]
