"""Passive tentacle arm (no control): checks that see its inertia and its Coriolis/centrifugal terms.

The controlled runs of the paper are heavily overdamped (nearly kinematic), so their claims barely depend
on M(p) and c(p, p'). These two analyses simulate the arm WITHOUT control and measure from the simulated
time series what the inertia terms decide:

- ``tentacle_hanging_chain``: small oscillations about the hanging equilibrium. The lowest frequencies are
  fitted to the simulated motion (FFT peaks, refined by a least-squares fit of sinusoids to the time
  series) and compared with (a) the continuum hanging chain (a heavy string), omega_n = (j_{0,n} / 2)
  sqrt(g / L), j_{0,n} the zeros of J0, and (b) the linearisation of the N-rod chain, omega^2 the
  eigenvalues of C^-1 K, built here from the rods' geometry (not from the plant's code): C = m W^T W + I Id
  (the rods' centre weights W, m = rho h, I = m h^2/12: eq 11's string), K = diag(m g (l - s_k)).
- ``tentacle_passive_energy``: a large passive swing; the total energy, computed here from the rods'
  velocities (r_k' = sum_j W_kj u_j', not from the plant's mass matrix), is conserved.

Both build their reference model from the arm's NOMINAL parameters (the spec's rho, l, g and the direction
of gravity, eqs 11-12 and 24), never from the plant's bodies: a plant ablation (issue 18) is then a
mismatch these checks see.

Both set their own initial shape (so that it does not depend on N, unlike the ``initial:`` state names).
Gravity: the spec's ``plant.gravity_direction``; the configs use -y so that the hanging arm lies along -y,
where (theta, q) = (pi, 0) is a regular point of the angles (hanging along -z would be cos q = 0).
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, PositiveFloat, PositiveInt

from pfnav.analysis.base import AnalysisSpec
from pfnav.output import write_csv
from pfnav.registry import register


def _simulate_from(spec, initial: np.ndarray):
    from pfnav.analysis.tentacle import _build, refuse_vertical_drop
    from pfnav.sim.simulate import simulate
    from pfnav.sim.system import build_system

    system = _build(build_system, [spec])
    if system.terms:
        raise ValueError(f"{spec.name}: the passive-arm analyses need a controller without terms")
    refuse_vertical_drop(spec, system.plant)
    system.initial = initial[None].copy()
    return system.plant, simulate(system, spec.sim)


def hanging_angles(plant) -> tuple[float, float]:
    """(theta, q) of a segment pointing along gravity."""
    g = plant.gravity_direction
    return float(np.arctan2(g[0], g[1])), float(np.arcsin(np.clip(g[2], -1.0, 1.0)))


def rod_matrices(segments: int, length: float, density: float, gravity: float):
    """The N-rod chain's inertia C (N x N, eq 11's string: uniform rods, no rotary inertia of the
    cross-section) and gravity stiffness K (N x N) about the hanging equilibrium."""
    h = length / segments
    m = density * h
    s = (np.arange(segments) + 0.5) * h
    weights = np.clip(s[:, None] - np.arange(segments)[None, :] * h, 0.0, h)
    inertia = m * weights.T @ weights + m * h**2 / 12 * np.eye(segments)
    return inertia, np.diag(m * gravity * (length - s))


def continuum_frequencies(count: int, length: float, gravity: float) -> np.ndarray:
    """omega_n = (j_{0,n} / 2) sqrt(g / L) of the hanging heavy string [rad/s]."""
    from scipy.special import jn_zeros

    return jn_zeros(0, count) / 2 * np.sqrt(gravity / length)


FITTED_PEAKS = 10


def fitted_frequencies(t: np.ndarray, signal: np.ndarray, count: int) -> np.ndarray:
    """The ``count`` lowest angular frequencies of the sampled ``signal`` (T,): the lowest peaks of its
    Blackman-Harris-windowed, zero-padded FFT, then refined together by a least-squares fit of sum_n (A_n cos w_n t +
    B_n sin w_n t) + c to the series (with up to ``FITTED_PEAKS`` peaks). Sorted ascending [rad/s]; NaN
    where the spectrum has fewer peaks."""
    from scipy.optimize import least_squares
    from scipy.signal import find_peaks
    from scipy.signal.windows import blackmanharris

    signal = signal - signal.mean()
    dt = t[1] - t[0]
    n_fft = 16 * len(t)
    spectrum = np.abs(np.fft.rfft(signal * blackmanharris(len(t)), n_fft))  # side lobes < -92 dB
    omega = 2 * np.pi * np.fft.rfftfreq(n_fft, dt)
    lobe = int(np.ceil(4 * n_fft / len(t)))  # the window's main-lobe half-width in bins
    peaks, _ = find_peaks(spectrum, height=1e-3 * spectrum.max(), distance=lobe)
    if len(peaks) == 0:
        return np.full(count, np.nan)
    guess = np.sort(omega[peaks[:FITTED_PEAKS]])  # fit more modes than wanted: the unfitted ones bias the fit

    def basis(w):
        return np.column_stack([np.cos(np.outer(t, w)), np.sin(np.outer(t, w)), np.ones_like(t)])

    def residual(w):
        design = basis(w)
        coefficients = np.linalg.lstsq(design, signal, rcond=None)[0]
        return design @ coefficients - signal

    fitted = np.sort(least_squares(residual, guess, x_scale=guess, xtol=1e-14, ftol=1e-14).x)[:count]
    return np.concatenate([fitted, np.full(count - len(fitted), np.nan)])  # NaN: fewer peaks than wanted


@register("analysis", "tentacle_hanging_chain")
class TentacleHangingChainSpec(AnalysisSpec):
    """Small oscillations of the passive hanging arm: frequencies fitted to the simulation vs the
    continuum hanging chain and the N-rod linearisation."""

    type: Literal["tentacle_hanging_chain"] = "tentacle_hanging_chain"
    amplitude: PositiveFloat = Field(0.01, description="initial deflection of every segment [rad]")
    modes: PositiveInt = Field(3, description="how many of the lowest frequencies are fitted")

    def execute(self, spec, run_dir: Path) -> dict:
        arm = spec.plant
        plant = arm.build()
        n = plant.segments
        theta0, q0 = hanging_angles(plant)
        if abs(np.cos(q0)) < 0.5:
            raise ValueError(f"{spec.name}: hanging along gravity {list(arm.gravity_direction)} puts the arm "
                             "near cos q = 0, where theta is undefined; use a horizontal gravity direction")
        # pulled aside as a straight line (every segment by the same angle), out of the plane of theta
        initial = np.concatenate([np.full(n, theta0), np.full(n, q0 + self.amplitude), np.zeros(2 * n)])
        plant, result = _simulate_from(spec, initial)
        if result.status[0] != "ok":  # e.g. gravity reversed (an ablation): no oscillation to fit
            return {"status": result.status[0], "error": result.errors[0], "segments": n}
        t, states = result.t, result.states[:, 0]
        deflection = np.sum(states[:, n : 2 * n] - q0, axis=1) * plant.h  # int (q - q0) ds
        tip_angle = states[:, 2 * n - 1] - q0  # the tip rod's angle: large in every mode (free end)
        write_csv(run_dir / "deflection.csv", ["t", "deflection", "tip_angle"],
                  np.column_stack([t, deflection, tip_angle]))
        measured = fitted_frequencies(t, tip_angle, self.modes)
        continuum = continuum_frequencies(self.modes, arm.length, arm.gravity)
        inertia, stiffness = rod_matrices(n, arm.length, arm.density, arm.gravity)
        from scipy.linalg import eigh

        linearised = np.sqrt(eigh(stiffness, inertia, eigvals_only=True))[: self.modes]
        rows = np.column_stack([np.arange(1, self.modes + 1), measured, continuum, linearised])
        write_csv(run_dir / "frequencies.csv", ["mode", "simulated_rad_s", "continuum_rad_s", "linearised_rad_s"],
                  rows)
        versus_linear = np.abs(measured / linearised - 1)

        def number(x):  # NaN (a mode not found) -> None, which fails its claims
            return float(x) if np.isfinite(x) else None

        return {
            "status": "ok",
            "segments": n,
            "lowest_frequency_rad_s": number(measured[0]),
            "lowest_frequency_hz": number(measured[0] / (2 * np.pi)),
            "frequencies_rad_s": [number(x) for x in measured],
            "continuum_frequencies_rad_s": continuum.tolist(),
            "linearised_frequencies_rad_s": linearised.tolist(),
            "lowest_vs_continuum_relative": number(abs(measured[0] / continuum[0] - 1)),
            "modes_vs_continuum_relative": [number(x) for x in np.abs(measured / continuum - 1)],
            "lowest_vs_linearised_relative": number(versus_linear[0]),
            "max_vs_linearised_relative": number(np.max(versus_linear)),
        }


def arm_energy(plant, states: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Kinetic and potential energy (T,) of the nominal arm (eqs 11-12, 24: uniform rods of mass rho h,
    spread m h^2/12, in the paper's frame) from its kinematics: T = sum m/2 |r_k'|^2 + I/2 |u_k'|^2."""
    from pfnav.plants.tentacle_arm import directions

    n, h = plant.segments, plant.length / plant.segments
    mass = plant.density * h
    theta, q, dtheta, dq = states[:, :n], states[:, n : 2 * n], states[:, 2 * n : 3 * n], states[:, 3 * n :]
    u, a, b = directions(theta, q)
    u_dot = a * dtheta[..., None] + b * dq[..., None]  # (T, N, 3)
    centre = (np.arange(n) + 0.5) * h
    weights = np.clip(centre[:, None] - np.arange(n)[None, :] * h, 0.0, h)  # rod k's centre: sum_j W_kj u_j
    centre_velocity = np.einsum("kj,tjd->tkd", weights, u_dot)
    kinetic = 0.5 * mass * np.sum(centre_velocity**2, axis=(1, 2)) + 0.5 * mass * h**2 / 12 * np.sum(
        u_dot**2, axis=(1, 2))
    centres = np.einsum("kj,tjd->tkd", weights, u)
    potential = -mass * plant.gravity * np.sum(centres @ plant.gravity_direction, axis=1)
    return kinetic, potential


@register("analysis", "tentacle_passive_energy")
class TentaclePassiveEnergySpec(AnalysisSpec):
    """A large passive swing: the total energy (from the rods' kinematics) is conserved."""

    type: Literal["tentacle_passive_energy"] = "tentacle_passive_energy"
    theta: float = Field(1.5707963267948966, description="initial theta of every segment [rad]")
    q: float = Field(0.3, description="initial q of every segment [rad]")
    twist: float = Field(0.4, description="initial theta' of every segment [rad/s]: a 3-D swing")

    def execute(self, spec, run_dir: Path) -> dict:
        n = spec.plant.segments
        initial = np.concatenate([np.full(n, self.theta), np.full(n, self.q), np.full(n, self.twist), np.zeros(n)])
        plant, result = _simulate_from(spec, initial)
        t, states = result.t[result.rows(0)], result.states[result.rows(0), 0]
        kinetic, potential = arm_energy(plant, states)
        energy = kinetic + potential
        theta0, q0 = hanging_angles(plant)
        hanging = np.concatenate([np.full(n, theta0), np.full(n, q0), np.zeros(2 * n)])[None]
        available = energy[0] - arm_energy(plant, hanging)[1][0]  # the energy above the hanging rest
        write_csv(run_dir / "energy.csv", ["t", "kinetic", "potential", "total"],
                  np.column_stack([t, kinetic, potential, energy]))
        swing = states[:, : 2 * n] - states[0, : 2 * n]
        return {
            "status": result.status[0],
            "error": result.errors[0],
            "segments": n,
            "energy_initial_j": float(energy[0]),
            "energy_available_j": float(available),
            "energy_relative_drift": float(np.max(np.abs(energy - energy[0])) / available),
            "kinetic_max_j": float(kinetic.max()),
            "max_angle_swing_rad": float(np.max(np.abs(swing))),
            "max_abs_q_rad": float(np.max(np.abs(states[:, n : 2 * n]))),
        }
