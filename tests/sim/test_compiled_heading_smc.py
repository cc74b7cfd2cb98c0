"""The attractor_dynamics and harmonic_smc components under jit against numpy, in their papers' settings:
per-point obstacles, sphere-traced sensor cones, the noise's hold index at a traced t, the SMC's moving
obstacles and terminal mode, and whole runs of both papers' typical systems (metrics to 1e-9)."""

import numpy as np

from pfnav.control.base import World
from pfnav.heading.sensors import SensorRingSpec, cone_readings
from pfnav.obstacles.motion import LinearSpec, StaticSpec
from pfnav.obstacles.obstacle import Obstacle
from pfnav.obstacles.shapes import CircleSpec, PolygonSpec, RectangleSpec
from pfnav.sim import compiled
from pfnav.sim.simulate import run_numpy
from pfnav.sim.system import build_system
from tests.sim.test_compiled import _metrics_agree, assert_close, spec_from_yaml

jax, jnp = compiled.jax_modules()
RNG = np.random.default_rng(11)


def traced(obj, call, *args):
    """``call(obj, *args)`` under jit with ``obj``'s arrays and every argument (t included) traced."""
    leaves = []
    template = compiled.split(obj, {}, leaves)
    program = jax.jit(lambda arrays, *a: call(compiled.rebuild(template, arrays), *a))
    return np.asarray(program([jnp.asarray(x) for x in leaves], *[jnp.asarray(a) for a in args]))


def _batched(name, shapes, motions):
    """An obstacle whose geometry and path differ per point (as a sweep chunk builds them)."""
    return Obstacle(name, shapes[0], motions[0], shapes[0].build(shapes), motions[0].build(motions))


def test_cone_readings_per_point_obstacles_and_traced_shapes():
    """Each row reads its own disc (sweeps draw obstacles per point); a rectangle and a polygon are sphere
    traced; numpy and jit agree."""
    batch = 4
    discs = [CircleSpec(center=(0.6 + 0.1 * b, 0.05 * b), radius=0.1 + 0.05 * b) for b in range(batch)]
    moves = [LinearSpec(velocity_xy=(0.0, 0.1 * b)) for b in range(batch)]
    boxes = [RectangleSpec(center=(-0.2 * b, 0.8), size=(0.4, 0.2 + 0.1 * b), angle=0.3 * b) for b in range(batch)]
    still = [StaticSpec()] * batch
    triangle = Obstacle("tri", PolygonSpec(vertices=[(0.0, -1.0), (0.5, -0.7), (-0.4, -0.6)]), StaticSpec())
    obstacles = [_batched("disc", discs, moves), _batched("box", boxes, still), triangle]
    position = RNG.uniform(-0.2, 0.2, (batch, 2))
    phi = RNG.uniform(-np.pi, np.pi, batch)
    ring = SensorRingSpec(count=8, n_rays=7, trace_steps=24)
    psi, d = cone_readings(position, phi, obstacles, 1.5, ring)
    assert np.isfinite(d).sum() >= batch  # the scene is seen
    for b in range(batch):  # row b with its own obstacles, unbatched
        own = [Obstacle("disc", discs[b], moves[b]), Obstacle("box", boxes[b], StaticSpec()), triangle]
        psi_b, d_b = cone_readings(position[b : b + 1], phi[b : b + 1], own, 1.5, ring)
        np.testing.assert_array_equal(d[b : b + 1], d_b)
        np.testing.assert_array_equal(psi[b : b + 1], psi_b)
    holder = World(plant=None, goal=np.zeros((batch, 2)), obstacles=obstacles)
    got = traced(holder, lambda w, p, h, t: jnp.stack(cone_readings(p, h, w.obstacles, t, ring)), position, phi, 1.5)
    want = np.stack([psi, d])
    np.testing.assert_array_equal(np.isinf(got), np.isinf(want))
    finite = np.isfinite(want)
    assert_close(got[finite], want[finite])


def _heading_world(batch, plant_spec=None):
    from pfnav.plants.heading_robot import HeadingRobotSpec
    from pfnav.spec.model import SimSpec

    plant_spec = plant_spec or HeadingRobotSpec()
    obstacles = [Obstacle("upper", CircleSpec(center=(0.0, 0.25), radius=0.1), StaticSpec()),
                 Obstacle("lower", CircleSpec(center=(0.0, -0.25), radius=0.1), StaticSpec())]
    return World(plant=plant_spec.build([plant_spec] * batch), goal=np.tile([1.2, 0.0], (batch, 1)),
                 obstacles=obstacles, seed=7, point_indices=np.arange(batch) + 3,
                 sim=SimSpec(t_final=2.0, dt=0.01))


def test_heading_noise_hold_index_at_a_traced_t():
    """The sample held at t (index floor(t / hold), clipped to the last) at traced times equals numpy's,
    across hold boundaries and past the horizon."""
    from pfnav.control.heading_noise import HeadingNoiseSpec

    spec = HeadingNoiseSpec(strength=1e-2, hold=0.05)
    term = spec.build([spec] * 3, _heading_world(3))
    state = RNG.uniform(0.5, 1.5, (3, 4))
    for t in (0.0, 0.049999, 0.05, 0.05 + 1e-12, 0.73, 1.999, 2.0, 2.5, 10.0):
        assert_close(traced(term, lambda f, x, s: f(s, x), state, t), term(t, state), rtol=0)
    assert np.all(term(0.0, state)[:, 0] != term(0.06, state)[:, 0])


def test_heading_terms_in_the_trap_scene():
    from pfnav.control.nlad_heading import NLADHeadingSpec, NLADVelocitySpec
    from pfnav.control.pfm_heading import PFMHeadingSpec, PFMSpeedSpec

    batch = 6
    world = _heading_world(batch)
    state = np.column_stack([RNG.uniform(-0.6, 0.3, batch), RNG.uniform(-0.3, 0.3, batch),
                             RNG.uniform(-np.pi, np.pi, batch), RNG.uniform(0.05, 0.3, batch)])
    specs = [NLADHeadingSpec(), NLADHeadingSpec(periodic="principal", sensors={"virtual_direction": "bearing"}),
             NLADVelocitySpec(), PFMHeadingSpec(law="sine", robot_radius=0.2), PFMHeadingSpec(law="polar"),
             PFMHeadingSpec(law="linear"), PFMSpeedSpec(min_speed=0.02)]
    for spec in specs:
        term = spec.build([spec] * batch, world)
        want = term(0.4, state)
        assert np.any(want != 0)
        assert_close(traced(term, lambda f, x, t: f(t, x), state, 0.4), want)


def _smc_system(batch):
    from pathlib import Path

    from pfnav.spec.load import load_spec

    spec = load_spec(Path("configs/harmonic_smc/monte_carlo.yaml"))
    return spec, build_system([spec] * batch)


def test_harmonic_smc_term_with_moving_obstacles_and_terminal_mode():
    """The SMC law at states near both obstacles (branches grown / saturated / base), in the blend, inside
    the terminal and hold radii: jit and numpy agree."""
    spec, system = _smc_system(8)
    term = system.terms[0]
    state = np.array([[-8.4, 1.0, 0.1, 0.8, 0.0], [-6.5, 1.2, -0.3, 1.0, 0.2], [-7.5, 1.4, 0.4, 0.6, -0.1],
                      [-3.0, 0.5, 2.0, 0.3, 0.5], [0.3, 0.1, 3.0, 0.2, 0.1], [0.005, -0.002, 1.0, 0.0, 0.0],
                      [-12.0, 2.0, 0.0, 0.0, 0.0], [-5.9, 1.0, 0.0, 1.0, 0.0]])
    for t in (0.5, 6.15, 8.65):
        out = term.evaluate(t, state)
        assert set(np.unique(np.concatenate([out["branch_obstacle1"], out["branch_obstacle2"]]))) >= {0.0, 1.0}
        assert_close(traced(term, lambda f, x, s: f(s, x), state, t), term(t, state))
    assert out["terminal"].sum() >= 2


TRAP = """
name: trap_parity
plant: {type: heading_robot}
obstacles:
  - {name: upper, shape: {type: circle, center: [0.0, 0.25], radius: 0.1}}
  - {name: lower, shape: {type: circle, center: [0.0, -0.25], radius: 0.1}}
controller:
  goal: [1.2, 0.0]
  goal_tolerance: 0.05
  terms:
    - {type: nlad_heading, name: heading, beta1: 25.790339917193062}
    - {type: heading_noise, name: noise, strength: 1.0e-3, hold: 0.05}
    - {type: nlad_velocity, name: velocity, v_max: 0.1}
initial: {x: -1.8, y: 0.0, phi: 0.0, v: 0.0}
sim: {t_final: 6.0, dt: 0.01, record_dt: 0.1, seed: 7, stop_at_goal: true, goal_speed_tolerance: 0.05}
"""


def test_nlad_run_matches_numpy():
    """The NLAD robot with its seeded noise (attractor_dynamics trap scene, 6 s): same metrics and samples."""
    base = spec_from_yaml(TRAP)
    specs = [base.model_copy(update={"initial": {**base.initial, "y": y, "phi": p}})
             for y, p in [(0.0, 0.0), (0.05, -0.05), (-0.08, 0.08)]]
    want = run_numpy(build_system(specs), base.sim)
    got = compiled.run_batch_compiled(build_system(specs), base.sim)
    _metrics_agree(want, got)
    for b in range(len(specs)):
        rows = want.result.rows(b)
        np.testing.assert_allclose(got.result.states[rows, b], want.result.states[rows, b], rtol=1e-9, atol=1e-12)


def test_harmonic_smc_run_matches_numpy():
    """Monte-Carlo scenes of harmonic_smc over the first 12 s (both obstacles met): same metrics."""
    spec, _ = _smc_system(1)
    sim = spec.sim.model_copy(update={"t_final": 12.0})
    specs = [spec.model_copy(update={"plant": spec.plant.model_copy(update={"mass": m, "Nt_phase": p})})
             for m, p in [(9.0, 0.0), (10.0, 1.0), (11.0, 2.0)]]
    want = run_numpy(build_system(specs), sim)
    got = compiled.run_batch_compiled(build_system(specs), sim)
    _metrics_agree(want, got)
