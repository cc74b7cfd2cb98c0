"""Simulate a harmonic_smc run, then log what the law computed at every logged sample (harmonic_smc Figs 5-8).

Writes ``timeseries.csv`` (the plain simulation) and ``reference.csv``: t, zeta, the three speed profiles of
eq 8 and vd, phi_d, phi_d', phi_e, s_t, s_r, the commanded torques, and per obstacle j the centre distance
delta1 (``r_<j>``), V_r, V_theta, beta, the security radius R~ (``radius_<j>``), d_j = delta1 - R~, the
blending weight mu_j and the distance from the robot point to the obstacle's boundary (``clearance_<j>``).
Every value is the term's own ``evaluate`` at the logged (t, state), so the figures read exactly what the
controller used.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat

from pfnav.analysis.base import AnalysisSpec
from pfnav.registry import register


def longest_excursion(t, outside) -> float:
    """The longest stretch of time [s] over which ``outside`` holds at consecutive samples."""
    longest, start = 0.0, None
    for k, flag in enumerate(outside):
        if flag and start is None:
            start = t[k]
        if start is not None and (not flag or k == len(t) - 1):
            longest = max(longest, (t[k] if flag else t[k - 1]) - start)
            start = None
    return float(longest)


def sliding_metrics(t, s_t, s_r, settle_time: float, eps_t: float, eps_r: float, final_window: float,
                    final_exclude: float = 0.0) -> dict:
    """How close to zero the sliding variables stay after ``settle_time`` (the reaching phase), and in the
    last ``final_window`` seconds of the run but the last ``final_exclude`` seconds (the arrival, where
    phi_d is undefined at the goal and d/dt sqrt(2 a0 zeta) diverges)."""
    after = t >= settle_time
    final = (t >= t[-1] - final_window) & (t < t[-1] - final_exclude)
    st, sr = np.abs(s_t[after]), np.abs(s_r[after])
    return {"settle_time": settle_time, "eps_t": eps_t, "eps_r": eps_r, "final_window": final_window,
            "final_exclude": final_exclude,
            "s_t_max_abs_final": float(np.abs(s_t[final]).max()), "s_r_max_abs_final": float(np.abs(s_r[final]).max()),
            "s_r_longest_excursion": longest_excursion(t[after], sr > eps_r),
            "s_t_max_abs": float(st.max()), "s_t_fraction_within": float(np.mean(st <= eps_t)),
            "s_r_max_abs": float(sr.max()), "s_r_median_abs": float(np.median(sr)),
            "s_r_fraction_within": float(np.mean(sr <= eps_r))}


def switching_events(t, nearest, branches: dict, weights: dict) -> np.ndarray:
    """Sample indices where the field switches (the events after which the paper lets s_r diverge): the
    nearest obstacle of section VI changes; an obstacle enters or leaves the blend (mu_j crosses 0: mu is
    continuous but its rate jumps, so phi_d' and s_r jump); or the radius branch (R / grown / Rbar, eqs
    19-20; a change R <-> grown is V_r changing sign) of an obstacle that weighs in the blend (mu > 0 on
    either sample) changes. Sample 0 (the start, at rest, off the reference) counts as an event."""
    changed = np.zeros(len(t), dtype=bool)
    changed[0] = True
    if nearest is not None:
        changed[1:] |= nearest[1:] != nearest[:-1]
    for name, branch in branches.items():
        mu = weights[name]
        changed[1:] |= (branch[1:] != branch[:-1]) & ((mu[1:] > 0) | (mu[:-1] > 0))
        changed[1:] |= (mu[1:] > 0) != (mu[:-1] > 0)
    return np.flatnonzero(changed)


def reaching_metrics(t, s_r, events: np.ndarray, eps_r: float, inertia_max: float, tau_r: float,
                     Nr_max: float, end: float) -> dict:
    """After each switching event, the time s_r takes to return to |s_r| <= eps_r against the reaching-time
    bound of eqs 11-13, and whether it stays there between events.

    With s_r' = c phi_e' + (tau_r - N_r)/J - phi_d'' and tau_r = -tau_r~ sign(s_r), the torque alone drives
    |s_r| down at >= (tau_r~ - N_r+)/J+ (eqs 3-5, 13); where the reference terms c phi_e' - phi_d'' are
    small (the paper's "bounded ... tau_r~ large enough") |s_r| reaches 0 within
    T = J+ |s_r(t_e+)| / (tau_r~ - N_r+), |s_r(t_e+)| the largest |s_r| on the two samples from the event.
    Events closer together than their bound are merged (the later one restarts the clock). s_r is known at
    the samples only: the switch happened within the sample before t_e and the return within the sample
    before it is seen, so a return counts as within the bound up to two samples late. ``end``: the time
    the analysis stops (the terminal mode)."""
    rate = (tau_r - Nr_max) / inertia_max
    slack = 2 * (t[1] - t[0])
    inside = np.abs(s_r) <= eps_r
    window = np.zeros(len(t), dtype=bool)  # samples within some event's bound
    reach, bounds, late, unreturned = [], [], 0, 0
    for k in events:
        if t[k] >= end:
            break
        jump = float(np.max(np.abs(s_r[k:k + 2])))
        bound = jump / rate
        later = np.flatnonzero(inside[k:] & (t[k:] < end))
        back = float(t[k + later[0]] - t[k]) if len(later) else float("inf")
        window |= (t >= t[k]) & (t <= t[k] + bound + 1e-9)
        nxt = events[events > k]
        if len(nxt) and t[nxt[0]] < t[k] + min(back, bound):
            continue  # the next event comes first: it restarts the clock
        if not np.isfinite(back):
            unreturned += 1
            continue
        reach.append(back)
        bounds.append(bound)
        late += back > bound + slack
    rest = (~window) & (t < end)
    return {"events": int(np.sum(t[events] < end)), "reaching_checked": len(reach) + unreturned,
            "reaching_unreturned": unreturned, "reaching_late": int(late + unreturned),
            "reaching_within_bound": float(np.mean(np.array(reach) <= np.array(bounds) + slack))
            if reach else None,
            "reaching_time_max": float(max(reach)) if reach else None,
            "reaching_bound_rate": rate,
            "between_events_fraction_within": float(np.mean(inside[rest])) if rest.any() else None,
            "between_events_max_abs": float(np.max(np.abs(s_r[rest]))) if rest.any() else None}


def arrival_metrics(t, zeta, speed, omega, terminal, tolerance: float) -> dict:
    """When the robot reaches the goal for good (zeta <= tolerance from then on), and how it ends."""
    outside = np.flatnonzero(zeta > tolerance)
    arrival = None if len(outside) and outside[-1] == len(t) - 1 else float(t[outside[-1] + 1] if len(outside)
                                                                              else t[0])
    entered = np.flatnonzero(terminal > 0)
    return {"arrival_time": arrival, "terminal_entry_time": float(t[entered[0]]) if len(entered) else None,
            "final_goal_distance": float(zeta[-1]), "final_speed": float(abs(speed[-1])),
            "final_turn_rate": float(abs(omega[-1])),
            "time_at_goal": float(t[-1] - arrival) if arrival is not None else 0.0}


def safe_zone_metrics(t, zeta, vd, a0: float, v0: float) -> dict:
    """Eq 27 from the logged reference: after the ramp (t >= v0/a0), vd < v0 exactly where zeta < v0^2/(2 a0).

    ``zeta_max_below_cruise``: the largest zeta with vd < v0 (the edge of the safe zone seen from inside);
    ``zeta_min_at_cruise``: the smallest zeta with vd = v0 (seen from outside)."""
    after = t >= v0 / a0
    below = after & (vd < v0 - 1e-9)
    cruise = after & ~below
    return {"radius_eq27": v0**2 / (2 * a0),
            "zeta_max_below_cruise": float(zeta[below].max()) if below.any() else None,
            "zeta_min_at_cruise": float(zeta[cruise].min()) if cruise.any() else None}


def paper_sliding_variables(t, phi, speed, omega, table: dict, a0: float, v0: float, c: float):
    """``(s_t, s_r, vd)`` of eqs 10-11 with vd of eq 8, from the logged state and the field's reference
    (phi_d of eq 7 and its rate along the motion, as the term logs them), not from the controller's own
    sliding variables: an ablated controller (eq 8 or eq 11 changed) is then judged by the paper's
    manifolds. In the terminal mode (not the paper's) the term's own reference is kept."""
    from pfnav.control.gradient_reference import desired_speed, wrap_angle

    terminal = table["terminal"] > 0
    vd = np.where(terminal, table["vd"], desired_speed(t, table["zeta"], a0, v0))
    s_t = speed - vd  # eq 10
    s_r = np.where(terminal, table["s_r"], c * wrap_angle(phi - table["phi_d"]) + omega - table["phi_d_rate"])
    return s_t, s_r, vd  # eq 11


def gain_metrics(a0: float, tau_t: float, tau_r: float, plant_spec, mass_max: float, inertia_max: float,
                 Nt_max: float, Nr_max: float) -> dict:
    """The gain-dominance condition of eqs 12-13 on the speed loop: the sign law keeps s_t = 0 on the ramp
    vd' = a0 (eq 8) only if the worst acceleration it can command, (tau_t~ - N_t+)/m, exceeds a0. ``margin``:
    at the configured m (and the configured N_t amplitude); ``worst_case_margin``: at the bounds (4)-(5),
    m = m+ and |N_t| = N_t+. The turning authority (tau_r~ - N_r)/J is reported beside (its demand
    c phi_e' - phi_d'' has no closed form)."""
    p = plant_spec
    authority = (tau_t - p.Nt_amplitude) / p.mass
    worst = (tau_t - Nt_max) / mass_max
    return {"a0": a0, "authority": authority, "margin": authority - a0, "worst_case_authority": worst,
            "worst_case_margin": worst - a0, "turning_authority": (tau_r - p.Nr_amplitude) / p.inertia,
            "worst_case_turning_authority": (tau_r - Nr_max) / inertia_max}


def cone_metrics(t, r, branch, min_rate: float = 0.1) -> dict:
    """The collision-cone branch against the measured approach: eqs 19-20 grow R~ exactly while the robot
    and the obstacle close in (V_r = dr/dt < 0, eq 14). dr/dt here is the central difference of the logged
    centre distance, independent of the law's V_r; samples where |dr/dt| < ``min_rate`` m/s (near a sign
    change of V_r, within a sample of it, or below beta's 0/0 guard) are left out."""
    rate = np.gradient(r, t)
    clear = np.abs(rate) >= min_rate
    agree = (branch > 0) == (rate < 0)
    return {"samples": int(clear.sum()), "fraction_agree": float(np.mean(agree[clear])) if clear.any() else None,
            "min_rate": min_rate}


def energy_metrics(t, speed, turn_rate, tau_t, tau_r, plant_spec, safety: float = 6.0) -> dict:
    """Work-energy balance of the unicycle (eqs 2-3), written from the plant spec, not from its code:
    E = m vC^2/2 + J omega^2/2 and E(t) - E(0) = integral of (tau_t - N_t) vC + (tau_r - N_r) omega dt,
    N = amplitude sin(frequency t + phase). The power is known at the samples, so the integral is the
    trapezoid rule; its error on interval k is about h^3 |P''_k| / 12 (P'' from second differences), and
    ``tolerance`` is ``safety`` times their sum: 6 covers a jump of P inside an interval, whose trapezoid
    error is up to h |jump| / 2 = 6 h^3 |P''| / 12 with P'' ~ jump / h^2. The check is meaningful when the
    samples are the integration steps (record_dt = dt) and the torque is continuous (a boundary layer)."""
    p = plant_spec
    n_t = p.Nt_amplitude * np.sin(p.Nt_frequency * t + p.Nt_phase)
    n_r = p.Nr_amplitude * np.sin(p.Nr_frequency * t + p.Nr_phase)
    energy = 0.5 * p.mass * speed**2 + 0.5 * p.inertia * turn_rate**2
    power = (tau_t - n_t) * speed + (tau_r - n_r) * turn_rate
    h = np.diff(t)
    work = np.concatenate([[0.0], np.cumsum(h * (power[1:] + power[:-1]) / 2)])
    residual = np.abs(energy - energy[0] - work)
    curvature = np.abs(np.diff(power, 2)) / h[1:] ** 2 if len(t) > 2 else np.zeros(1)
    local = np.concatenate([[0.0], h[1:] ** 3 * curvature / 12])
    tolerance = safety * float(np.sum(local)) + 1e-9
    return {"residual_max": float(residual.max()), "tolerance": tolerance,
            "residual_ratio": float(residual.max() / tolerance), "energy_max": float(energy.max()),
            "work_abs_max": float(np.abs(work).max())}


@register("analysis", "smc_reference")
class SMCReferenceSpec(AnalysisSpec):
    """Simulate, then log the harmonic_smc reference, sliding variables and radii per sample (Figs 5-8)."""

    type: Literal["smc_reference"] = "smc_reference"
    term: str = Field("smc", description="name of the harmonic_smc term")
    settle_time: NonNegativeFloat = Field(1.0, description="end of the reaching phase for the sliding metrics [s]")
    eps_t: PositiveFloat = Field(0.05, description="|s_t| band [m/s]")
    eps_r: PositiveFloat = Field(0.05, description="|s_r| band [rad/s]")
    final_window: PositiveFloat = Field(5.0, description="the last seconds of the run for the *_final metrics")
    final_exclude: NonNegativeFloat = Field(0.25, description="... but the last seconds (arrival at the goal)")
    inertia_max: PositiveFloat = Field(11.0, description="J+ of the bounds (4) [kg m^2], for the reaching bound")
    Nr_max: NonNegativeFloat = Field(0.5, description="N_r+ of the bounds (5) [N m], for the reaching bound")
    mass_max: PositiveFloat = Field(11.0, description="m+ of the bounds (4) [kg], for the gain dominance")
    Nt_max: NonNegativeFloat = Field(0.5, description="N_t+ of the bounds (5) [N], for the gain dominance")

    def execute(self, spec, run_dir: Path) -> dict:
        from pfnav.output import write_csv

        system, result, metrics = self.simulate_run(spec, run_dir)
        if self.term not in system.term_names:
            raise ValueError(f"smc_reference: no term named {self.term!r}; terms are {system.term_names}")
        term = system.terms[system.term_names.index(self.term)]
        rows = result.rows(0)
        t, states = result.t[rows], result.states[rows, 0]
        logged = [term.evaluate(tk, states[k:k + 1]) for k, tk in enumerate(t)]
        table = {key: np.array([row[key][0] for row in logged]) for key in logged[0]}
        for name, distance in result.obstacle_distances.items():
            table[f"clearance_{name}"] = distance[rows, 0]
        s = term.spec
        state_names = system.plant.state_names
        table["s_t_control"], table["s_r_control"] = table["s_t"], table["s_r"]
        table["s_t"], table["s_r"], table["vd_eq8"] = paper_sliding_variables(
            t, states[:, state_names.index("phi")], states[:, state_names.index("vC")],
            states[:, state_names.index("omega")], table,
            s.a0, s.v0, s.c)
        columns = ["t", *table]
        write_csv(run_dir / "reference.csv", columns, np.column_stack([t, *table.values()]))
        # The paper's law is judged before the terminal mode (not the paper's) takes over.
        entered = np.flatnonzero(table["terminal"] > 0)
        end = float(t[entered[0]]) if len(entered) else float(t[-1]) + 1.0
        law = t < end
        metrics["sliding"] = sliding_metrics(t[law], table["s_t"][law], table["s_r"][law], self.settle_time,
                                             self.eps_t, self.eps_r, self.final_window, self.final_exclude)
        names = term.obstacle_names
        events = switching_events(t, table.get("nearest"), {n: table[f"branch_{n}"] for n in names},
                                  {n: table[f"mu_{n}"] for n in names}) if names else np.array([0])
        metrics["sliding"].update(reaching_metrics(t, table["s_r"], events, self.eps_r, self.inertia_max, s.tau_r,
                                                   self.Nr_max, end))
        metrics["arrival"] = arrival_metrics(t, table["zeta"], states[:, system.plant.state_names.index("vC")],
                                             states[:, system.plant.state_names.index("omega")], table["terminal"],
                                             system.goal_tolerance)
        metrics["safe_zone"] = safe_zone_metrics(t, table["zeta"], table["vd"], s.a0, s.v0)
        metrics["collision_cone"] = {n: cone_metrics(t, table[f"r_{n}"], table[f"branch_{n}"]) for n in names}
        metrics["security_radius_min"] = {n: float(table[f"radius_{n}"].min()) for n in term.obstacle_names}
        metrics["security_radius_max"] = {n: float(table[f"radius_{n}"].max()) for n in term.obstacle_names}
        metrics["centre_min_distance"] = {n: float(table[f"r_{n}"].min()) for n in term.obstacle_names}
        metrics["centre_max_distance"] = {n: float(table[f"r_{n}"].max()) for n in term.obstacle_names}
        goal = system.goal[0]
        metrics["obstacle_goal_min_distance"] = {
            n: float(min(np.linalg.norm(term.obstacle_states(tk)[0][0, j] - goal) for tk in t))
            for j, n in enumerate(term.obstacle_names)}
        metrics["sliding"]["control_s_r_deviation"] = float(np.max(np.abs(table["s_r"] - table["s_r_control"])[law]))
        metrics["sliding"]["control_vd_deviation"] = float(np.max(np.abs(table["vd_eq8"] - table["vd"])[law]))
        metrics["energy"] = energy_metrics(t, states[:, state_names.index("vC")], states[:, state_names.index("omega")],
                                           table["tau_t"], table["tau_r"], spec.plant)
        metrics["gain_dominance"] = gain_metrics(s.a0, s.tau_t, s.tau_r, spec.plant, self.mass_max, self.inertia_max,
                                                 self.Nt_max, self.Nr_max)
        metrics["final_speed"] = float(abs(states[-1, system.plant.state_names.index("vC")]))
        metrics["final_vd"] = float(table["vd"][-1])
        return metrics
