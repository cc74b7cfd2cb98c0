"""The tentacle arm (plant, gravity compensation, shape PD, repulsion, energy model) on the compiled engine
against the numpy engine: test 2 with fixed-step RK4 through the obstacle's range (the tip passes the point
at t ~ 0.054 s), two placements of the point in one batch."""

import numpy as np

from pfnav.sim import compiled
from pfnav.sim.simulate import run_numpy
from pfnav.sim.system import build_system
from pfnav.spec.load import load_spec
from tests.conftest import CONFIGS
from tests.sim.test_compiled import _metrics_agree


def test_tentacle_test2_rk4_matches_numpy():
    overrides = ["sim.integrator=rk4", "sim.dt=2e-4", "sim.record_dt=2e-3", "sim.t_final=0.06", "figures=[]"]
    base = load_spec(CONFIGS / "tentacle" / "test2.yaml", overrides)
    specs = [load_spec(CONFIGS / "tentacle" / "test2.yaml", [*overrides, f"controller.terms[2].point[0]={x}"])
             for x in (0.095, 0.11)]
    want = run_numpy(build_system(specs), base.sim)
    got = compiled.run_batch_compiled(build_system(specs), base.sim)
    assert np.all(want.metrics["term_peak_control.repulsion"] > 0)  # the repulsion acted in both rows
    _metrics_agree(want, got)


def test_the_analytic_jacobian_is_jax_jacfwd_of_the_derivative():
    """System.jacobian (the implicit solvers' hand-derived Jacobian: plant and terms) against forward-mode
    autodiff of the whole system derivative, at states where the repulsion acts: the same to rounding
    (measured 4e-15 of max |J| along test 2's motion, 4e-14 at N = 32)."""
    import dataclasses

    jax, jnp = compiled.jax_modules()
    spec = load_spec(CONFIGS / "tentacle" / "test2.yaml", [])
    system = build_system([spec, spec])
    rng = np.random.default_rng(5)
    state = np.concatenate([0.12 + 0.03 * rng.normal(size=(2, 8)), 0.3 * rng.normal(size=(2, 8))], axis=1)
    leaves: list = []
    template = compiled.split(dataclasses.replace(system, padded=None), {}, leaves)

    def jacobian(arrays, x):  # the rows are independent: one offset z shared by every row gives d f_b / d x_b
        rebuilt = compiled.rebuild(template, arrays)
        return jax.jacfwd(lambda z: rebuilt.derivative(0.0, x + z))(jnp.zeros(x.shape[1]))

    autodiff = np.asarray(jax.jit(jacobian)(leaves, state))
    assert np.abs(system.terms[2].state_jacobian(0.0, state)).max() > 1.0  # the repulsion's part is in it
    exact = system.jacobian(0.0, state)
    np.testing.assert_allclose(exact, autodiff, rtol=0, atol=1e-12 * np.abs(autodiff).max())
