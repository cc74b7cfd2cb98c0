"""Gamma_T, Gamma_o, xi_r and xi_n of vector_potential's BLAC (section "The BLAC", eq 5, and the LAC steps
1-2 of eq 8) derived from the target and u_g, per sweep point, on the arc coordinate of
:mod:`pfnav.fields.boundary`.

The paper: "partition Gamma into two parts Gamma_T and Gamma_o such that when u_1 = u_Gamma1n [PPC only],
q(t1) in Gamma_T then lim q(t) in T; q(t1) in Gamma_o then lim q(t) in Gamma_o", and "u_1 is dependent on
u_g and the geometry of the corresponding obstacle". The reading taken here is the quasi-static one (the
robot at rest on the boundary, the PPC holding it against u_g): at each boundary sample, u_g's force at
rest f = J^-T (-kp (q - q_d)) (joint PD; -kp (x - x_d) for a task-space PD) either pulls away from the
obstacle (f . n > 0) along a path that clears it (the straight segment from q to q_d in u_g's space, the
path of a well-damped PD, mapped to the plane, never enters the obstacle): the robot leaves Gamma and u_g
takes it to the target, an exit, in Gamma_T; or u_g slides it along Gamma in the direction of f . t (where
f presses it on, and also where f pulls away but the path to the target is blocked: the robot comes back).
A sample belongs to Gamma_T when sliding from it ends at an exit, to Gamma_o when it ends where the
sliding reverses (a rest point of PPC + u_g: the local minimum of Fig 7). Inertia is neglected;
tests/control/test_partition.py compares the partition with PPC-only simulations started at rest.

Then (all per point, all automatic):
- xi_r: the Gamma_T sample nearest to the target ("xi_r is a point on Gamma_T"; from there u_g sweeps the
  robot to the target).
- the route: from the rest point P of the largest trapping basin, the way round (counter-clockwise or
  clockwise) whose barrier of u_g's potential U = kp |q - q_d|^2 / 2 along Gamma, up to the first Gamma_T
  sample, is lower: the LAC has to work least against u_g.
- xi_n: the last Gamma_o sample on the other side of P (where sliding from P's basin reverses toward the
  other route). The LAC flows from xi_n to xi_r along both arcs, so P's whole basin is driven along the
  chosen route.
- the clamp's weight: 1 on Gamma_o, 0 on Gamma_T, ramped linearly over ``ramp`` of arc at the ends.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class Partition:
    """Per point ``b`` and boundary sample ``k`` (arrays ``(B, K)``): ``target_part`` (Gamma_T),
    ``direction`` (+1: the LAC drives counter-clockwise, -1 clockwise), ``clamp`` (weight of the clamp);
    and per point the sample indices ``xi_r``, ``xi_n``, ``rest`` (P)."""

    target_part: np.ndarray
    direction: np.ndarray
    clamp: np.ndarray
    xi_r: np.ndarray
    xi_n: np.ndarray
    rest: np.ndarray


def goal_static_force(plant, points: np.ndarray, goal: np.ndarray, space: str) -> tuple[np.ndarray, np.ndarray]:
    """u_g's force at rest (per unit kp) at ``points (B, K, 2)`` for goals ``(B, 2)``, as a task-space force
    ``(B, K, 2)``, and u_g's potential per unit kp ``(B, K)``."""
    B, K, _ = points.shape
    flat = points.reshape(B * K, 2)
    goal_rows = np.repeat(goal, K, axis=0)
    if space == "task":
        error = flat - goal_rows
        return (-error).reshape(B, K, 2), 0.5 * np.sum(error**2, axis=1).reshape(B, K)
    q = plant.configuration_from_task(flat)
    error = q - plant.configuration_from_task(goal_rows)
    state = np.hstack([q, np.zeros_like(q)])
    jacobian_t = np.swapaxes(plant.jacobian(state), 1, 2)  # J^T (m, d)
    force = np.linalg.solve(jacobian_t, -error[..., None])[..., 0]
    return force.reshape(B, K, 2), 0.5 * np.sum(error**2, axis=1).reshape(B, K)


PATH_BLOCK = 400_000  # path samples per block of path_clear (~50 MB of temporaries)


def path_clear(plant, shape, points: np.ndarray, goal: np.ndarray, space: str, samples: int = 40) -> np.ndarray:
    """``(B, K)``: the straight segment from each of ``points (B, K, 2)`` to its row's goal in u_g's space
    (joint or task), mapped to the plane, stays out of ``shape`` (sdf > 0 at ``samples`` points)."""
    B, K, _ = points.shape
    flat = points.reshape(B * K, 2)
    goal_rows = np.repeat(goal, K, axis=0)
    s = np.linspace(0.0, 1.0, samples)[:, None, None]
    clear = np.empty(B * K, dtype=bool)
    block = max(1, PATH_BLOCK // samples)  # segments per block: memory bounded whatever the batch size
    for start in range(0, B * K, block):
        rows = slice(start, start + block)
        ends, goals = flat[rows], goal_rows[rows]
        n = len(ends)
        if space == "task":
            path = ends[None] + s * (goals - ends)[None]
        else:
            q, q_d = plant.configuration_from_task(ends), plant.configuration_from_task(goals)
            joint = (q[None] + s * (q_d - q)[None]).reshape(-1, 2)
            path = plant.task_position(np.hstack([joint, np.zeros_like(joint)])).reshape(samples, n, 2)
        clear[rows] = shape.signed_distance(path.reshape(-1, 2)).reshape(samples, n).min(axis=0) > 0
    return clear.reshape(B, K)


def partition(loop, force: np.ndarray, potential: np.ndarray, goal: np.ndarray, clear: np.ndarray,
              ramp: float = 0.05) -> Partition:
    """See the module docstring. ``force (B, K, 2)`` and ``potential (B, K)`` from :func:`goal_static_force`
    at the loop's samples, ``clear (B, K)`` from :func:`path_clear`."""
    B, K, _ = force.shape
    k = np.broadcast_to(np.arange(K), (B, K))
    normal = np.sum(force * loop.normals, axis=-1)
    along = np.sum(force * loop.tangents, axis=-1)
    exit_ = (normal > 0) & clear
    step = np.where(along > 0, 1, -1)
    ahead = np.take_along_axis(step, (k + step) % K, axis=1)
    ahead_exit = np.take_along_axis(exit_, (k + step) % K, axis=1)
    reverses = (ahead != step) & ~ahead_exit  # the sliding turns back here: a rest point of PPC + u_g
    terminal = exit_ | reverses
    pointer = np.where(terminal, k, (k + step) % K)
    for _ in range(int(np.ceil(np.log2(K))) + 1):  # pointer jumping: every sample to where its sliding ends
        pointer = np.take_along_axis(pointer, pointer, axis=1)
    target_part = np.take_along_axis(exit_, pointer, axis=1)
    if not target_part.any(axis=1).all():
        raise ValueError("no part of the obstacle's boundary leads to the target (u_g presses on it everywhere)")
    rows = np.arange(B)
    trapped = np.where(target_part, -1, pointer)
    rest = np.array([np.bincount(t[t >= 0], minlength=K).argmax() if (t >= 0).any() else 0 for t in trapped])
    xi_r = np.argmin(np.where(target_part, np.linalg.norm(loop.points[None] - goal[:, None], axis=-1), np.inf), axis=1)
    if not (~target_part).any():
        return Partition(target_part, np.ones((B, K), int), np.zeros((B, K)), xi_r, xi_r, xi_r)

    def first_target(sign):
        offsets = np.arange(K)
        idx = (rest[:, None] + sign * offsets[None]) % K
        hit = np.take_along_axis(target_part, idx, axis=1)
        first = np.argmax(hit, axis=1)
        barrier = np.max(np.where(offsets[None] <= first[:, None], np.take_along_axis(potential, idx, axis=1),
                                  -np.inf), axis=1) - potential[rows, rest]
        return first, barrier

    first_ccw, barrier_ccw = first_target(1)
    first_cw, barrier_cw = first_target(-1)
    route = np.where(barrier_ccw <= barrier_cw, 1, -1)
    back = np.where(route == 1, first_cw, first_ccw)  # offset of the first Gamma_T sample the other way
    xi_n = (rest - route * (back - 1)) % K
    offset = ((k - xi_n[:, None]) * route[:, None]) % K
    offset_r = ((xi_r - xi_n) * route) % K
    direction = np.where((offset > 0) & (offset < offset_r[:, None]), route[:, None], -route[:, None])
    clamp = ramped(~target_part, max(1, int(round(ramp / (loop.length / K)))))
    return Partition(target_part, direction, clamp, xi_r, xi_n, rest)


def ramped(mask: np.ndarray, width: int) -> np.ndarray:
    """``mask (B, K)`` on a closed loop as 0/1 weights with linear ramps of ``width`` samples centred on its
    edges (circular moving average)."""
    kernel = np.ones(width) / width
    values = mask.astype(float)
    padded = np.concatenate([values[:, -width:], values, values[:, :width]], axis=1)
    smooth = np.array([np.convolve(row, kernel, mode="same") for row in padded])
    return smooth[:, width:-width]
