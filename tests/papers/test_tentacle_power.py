"""tentacle power tests: every declared ablation of the tentacle components (issue 18) fails at least one
`paper` claim or physics `check` of the paper's configs (the kill, by hand, that `pfnav power` tabulates).

The controlled runs (tests 1-2) catch the broken CONTROL ingredients and, since the gravity compensation is
eq 12's gradient from the nominal parameters and Gamma_T is eq 24 summed in the analysis, the plant's
gravity, mass distribution and angle frame (paper claims); the inertia ingredients are caught by physics
checks: Fig 3c's t = 0 acceleration against the rods' M (test1.yaml), the hanging chain's frequencies and
the passive swing's energy."""

import pytest

from pfnav.runner import run_config
from tests.conftest import CONFIGS
from tests.power import failing_paper_claims

TENTACLE = CONFIGS / "tentacle"
TARGET = {"arm.final_max_angle_error", "arm.final_max_joint_to_target"}  # test 1's paper claims
START = ["sim.t_final=0.05"]  # enough for the t = 0 acceleration check (Fig 3c)
# negative damping: the fast modes grow as exp(7500 t), which stalls LSODA; 3 ms of fixed-step RK4 (stable
# for the intact arm: dt 7500 /s = 0.075) show the acceleration far above its t = 0 peak
SHORT_RK4 = ["sim.integrator=rk4", "sim.dt=1.0e-5", "sim.record_dt=1.0e-4", "sim.t_final=0.003",
             "analysis.start_detail=0"]

# (ablation override, config, extra overrides, the claims of which at least one must fail, their kind)
KILLS = [
    ("plant.ablate=[gravity_sign]", "test1.yaml", [], TARGET, "paper"),
    ("plant.ablate=[point_masses]", "test1.yaml", [], TARGET, "paper"),
    ("plant.ablate=[mirrored_theta]", "test1.yaml", [], {"arm.final_max_joint_to_target"}, "paper"),
    ("plant.ablate=[mirrored_q]", "test1.yaml", [], TARGET, "paper"),
    ("plant.ablate=[mass_error]", "test1.yaml", [], TARGET, "paper"),
    ("plant.ablate=[rotary_inertia]", "test1.yaml", START, {"arm.peak_acceleration_vs_rods"}, "check"),
    ("plant.ablate=[inertia_coupling]", "test1.yaml", START, {"arm.peak_acceleration_vs_rods"}, "check"),
    ("plant.ablate=[inertia_x10]", "test1.yaml", START, {"arm.peak_acceleration_vs_rods"}, "check"),
    ("plant.ablate=[coriolis]", "passive_energy.yaml", ["sim.t_final=0.2"], {"energy_relative_drift"}, "check"),
    ("plant.ablate=[centrifugal]", "passive_energy.yaml", ["sim.t_final=0.2"], {"energy_relative_drift"}, "check"),
    ("controller.terms[0].ablate=[sign]", "test1.yaml", [], TARGET, "paper"),
    ("controller.terms[0].ablate=[omitted]", "test1.yaml", [], TARGET, "paper"),
    ("controller.terms[1].ablate=[proportional]", "test1.yaml", [], TARGET, "paper"),
    ("controller.terms[1].ablate=[derivative]", "test1.yaml", [], TARGET, "paper"),
    ("controller.terms[1].ablate=[proportional_sign]", "test1.yaml", ["sim.t_final=0.3"], TARGET, "paper"),
    ("controller.terms[1].ablate=[derivative_sign]", "test1.yaml", SHORT_RK4, {"arm.peak_acceleration_vs_rods"},
     "check"),
    ("controller.terms[2].ablate=[sign]", "test2.yaml", [], {"arm.obstacle_min_distance"}, "paper"),
    ("controller.terms[2].ablate=[omitted]", "test2.yaml", [], {"arm.obstacle_min_distance"}, "paper"),
    ("controller.terms[2].ablate=[gradient_factor]", "test2.yaml", [], {"arm.obstacle_min_distance"}, "paper"),
]


def _failing(config, overrides, out, kind):
    if kind == "paper":
        return {c.metric for c in failing_paper_claims(config, overrides, out)}
    outcome = run_config(config, overrides, out=out, force=True, workers=1, progress=False, draw=False)
    return {c.metric for c in outcome.claims if c.kind == kind and not c.passed}


@pytest.mark.parametrize(("ablation", "config", "extra", "claims", "kind"), KILLS, ids=[k[0] for k in KILLS])
def test_each_ablation_fails_a_claim(tmp_path, ablation, config, extra, claims, kind):
    failing = _failing(TENTACLE / config, [ablation, *extra], tmp_path, kind)
    assert claims & failing, f"{ablation} on {config}: none of {sorted(claims)} failed (failing: {sorted(failing)})"


def test_the_short_runs_pass_their_check_on_the_intact_arm(tmp_path):
    """The shortened runs above are fair: the intact arm passes the check they use."""
    for extra in (START, SHORT_RK4):
        assert "arm.peak_acceleration_vs_rods" not in _failing(TENTACLE / "test1.yaml", extra, tmp_path, "check")


def test_every_declared_ablation_is_killed_here():
    """The table above covers every ablation the tentacle components declare (a new one needs its kill)."""
    from pfnav.control.tentacle import TentacleGravityCompensationSpec, TentacleRepulsionSpec, TentacleShapePDSpec
    from pfnav.plants.tentacle_arm import TentacleArmSpec

    declared = {f"plant.ablate=[{a}]" for a in TentacleArmSpec.ablations}
    for index, spec in enumerate((TentacleGravityCompensationSpec, TentacleShapePDSpec, TentacleRepulsionSpec)):
        declared |= {f"controller.terms[{index}].ablate=[{a}]" for a in spec.ablations}
    assert declared == {k[0] for k in KILLS}


@pytest.mark.parametrize("ablation", ["rotary_inertia", "point_masses", "inertia_coupling", "inertia_x10"])
def test_the_hanging_chain_sees_the_mass_distribution(tmp_path, ablation):
    """The same ingredients through the passive arm's frequencies (the string's linearisation and the
    continuum): rotary inertia shifts mode 3 by 1.2 %, point masses mode 1 by -5.5 %."""
    failing = _failing(TENTACLE / "hanging_chain.yaml", [f"plant.ablate=[{ablation}]"], tmp_path, "check")
    assert failing & {"lowest_vs_continuum_relative", "max_vs_linearised_relative"}


@pytest.mark.slow  # ~25 s: LSODA grinds on the diverging arm (make power-matrix runs this path in CI too)
def test_a_diverging_convergence_run_is_a_failed_run_not_a_crash(tmp_path):
    """`pfnav power` ran convergence.yaml with the PD's derivative sign flipped: the N = 4 arm diverges. The
    analysis reports a failed run (exit 3 in `pfnav run`) whose claims are unmeasured and fail, and the
    figure it could not get data for is skipped; it used to raise and end the whole kill matrix."""
    outcome = run_config(CONFIGS / "tentacle" / "convergence.yaml",
                         ["controller.terms[1].ablate=[derivative_sign]", "analysis.segments=[4, 8, 16]",
                          "sim.t_final=0.1"],
                         out=tmp_path, force=True, workers=1, progress=False)
    assert outcome.failure is not None and "N = 4" in outcome.failure
    assert outcome.claims and not any(c.passed for c in outcome.claims)
    assert all(c.measured is None for c in outcome.claims)
    assert outcome.figures == []  # skipped with a warning: convergence.csv was never written
