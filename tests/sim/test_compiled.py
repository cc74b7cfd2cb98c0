"""The compiled engine against the numpy reference: every registered component under jit, whole runs, stops,
determinism across batch sizes, compile reuse and the numpy fallback."""

import numpy as np
import pytest

from pfnav.control.base import World
from pfnav.registry import registered
from pfnav.sim import compiled, simulate
from pfnav.sim.simulate import run_batch, run_numpy
from pfnav.sim.system import build_system
from tests.components.test_every_component import BATCH, _world_for

jax, jnp = compiled.jax_modules()


def spec_from_yaml(text: str):
    import yaml

    from pfnav.spec.model import validate_spec

    return validate_spec(yaml.safe_load(text), "test spec")

# Components whose numerics are not yet written against pfnav.arrays (none now: every registered component
# traces): they must fail to trace (so that this
# list is kept true), and systems using them run on the numpy engine with one note.
NOT_YET_COMPILED = {
    "plant": set(),
    "term": set(),
    "constraint": set(),
    "shape": set(),
    "motion": set(),
}


def under_jit(obj, call, *args):
    """``call(obj, *args)`` traced by jax with ``obj``'s arrays as arguments (as the engine does)."""
    leaves = []
    template = compiled.split(obj, {}, leaves)
    program = jax.jit(lambda arrays, *a: call(compiled.rebuild(template, arrays), *a))
    return np.asarray(program([jnp.asarray(x) for x in leaves], *[jnp.asarray(a) for a in args]))


def assert_close(got, want, rtol=1e-12):
    want = np.asarray(want, dtype=float)
    np.testing.assert_allclose(got, want, rtol=rtol, atol=rtol * max(1.0, float(np.max(np.abs(want), initial=0))))


def _expect(kind, name, check):
    """Run ``check``; a component listed as not yet compiled must fail to trace instead."""
    if name in NOT_YET_COMPILED[kind]:
        with pytest.raises((jax.errors.TracerArrayConversionError, jax.errors.ConcretizationTypeError)):
            check()
        return
    check()


def _params(kind):
    return [pytest.param(name, cls, id=f"{kind}:{name}") for name, cls in registered(kind).items()]


RNG = np.random.default_rng(3)


@pytest.mark.parametrize(("name", "cls"), _params("plant"))
def test_plant_derivative_compiled(name, cls):
    spec = cls.example()
    plant = spec.build([spec] * BATCH)
    state = RNG.uniform(0.5, 1.5, (BATCH, plant.n_states))
    control = RNG.normal(size=(BATCH, plant.n_controls))

    def check():
        assert_close(under_jit(plant, lambda p, x, u: p.derivative(0.3, x, u), state, control),
                     plant.derivative(0.3, state, control))
        assert_close(under_jit(plant, lambda p, x: p.task_position(x), state), plant.task_position(state))
        assert_close(under_jit(plant, lambda p, x: p.task_velocity(x), state), plant.task_velocity(state))

    _expect("plant", name, check)


@pytest.mark.parametrize(("name", "cls"), _params("term"))
def test_term_compiled(name, cls):
    spec = cls.example()
    world = _world_for(spec)
    term = spec.build([spec] * BATCH, world)
    state = RNG.uniform(0.5, 1.5, (BATCH, world.plant.n_states))
    _expect("term", name, lambda: assert_close(under_jit(term, lambda f, x: f(0.2, x), state), term(0.2, state)))


@pytest.mark.parametrize(("name", "cls"), _params("constraint"))
def test_constraint_compiled(name, cls):
    spec = cls.example()
    world = _world_for(spec)
    constraint = spec.build([spec] * BATCH, world)
    state = RNG.uniform(-1, 1, (BATCH, world.plant.n_states))

    def check():
        assert_close(under_jit(constraint, lambda c, x: c.margin(x), state), constraint.margin(state))
        term = constraint.term()
        if term is not None:
            assert_close(under_jit(term, lambda f, x: f(0.0, x), state), term(0.0, state))

    _expect("constraint", name, check)


@pytest.mark.parametrize(("name", "cls"), _params("shape"))
def test_shape_compiled(name, cls):
    shape = cls.example().build()
    points = RNG.uniform(-2, 2, (BATCH, 2))

    def check():
        assert_close(under_jit(shape, lambda s, p: s.signed_distance(p), points), shape.signed_distance(points))
        assert_close(under_jit(shape, lambda s, p: s.normal(p), points), shape.normal(points), rtol=1e-9)

    _expect("shape", name, check)


@pytest.mark.parametrize(("name", "cls"), _params("motion"))
def test_motion_compiled(name, cls):
    motion = cls.example().build()
    _expect("motion", name, lambda: assert_close(under_jit(motion, lambda m, t: m.offset(t), 1.7), motion.offset(1.7)))


SCENE = """
name: scene
plant: {type: point_mass_2d, mass: 1.0, damping: 0.5}
controller:
  goal: [6.0, 0.0]
  goal_tolerance: 0.1
  terms:
    - {type: khatib_attractive, xi: 1.0}
    - {type: khatib_repulsive, eta: 0.5, d0: 1.5}
obstacles:
  - {name: a, shape: {type: circle, center: [3.0, 0.3], radius: 0.8}}
  - {name: b, shape: {type: circle, center: [5.0, -0.6], radius: 0.4}}
initial: {x: 0.0, y: 0.0, vx: 0.0, vy: 0.0}
sim: {t_final: 30.0, dt: 1.0e-2, record_dt: 3.0e-2, stop_at_goal: true, goal_speed_tolerance: 0.1}
"""


def _metrics_agree(want, got, rtol=1e-9):
    assert want.status == got.status and want.errors == got.errors
    np.testing.assert_allclose(got.final_time, want.final_time, rtol=0, atol=1e-12)
    assert set(want.metrics) == set(got.metrics)
    for name, values in want.metrics.items():
        values = np.asarray(values, dtype=float)
        np.testing.assert_allclose(np.asarray(got.metrics[name], dtype=float), values, rtol=rtol,
                                   atol=rtol * max(1.0, float(np.nanmax(np.abs(values), initial=0))),
                                   err_msg=name, equal_nan=True)


def _batch(text: str, starts):
    """Specs of ``text`` with the initial x, y of each row."""
    base = spec_from_yaml(text)
    return [base.model_copy(update={"initial": {**base.initial, "x": x, "y": y}}) for x, y in starts]


def test_run_with_stops_matches_numpy():
    """Points that arrive early (stop_at_goal, between samples) and ones that never do: same metrics, status,
    final times and kept samples as the numpy engine."""
    specs = _batch(SCENE, [(0.0, 0.0), (0.0, 1.5), (4.5, 1.0), (5.9, 0.0), (1.0, -2.0)])
    want = run_numpy(build_system(specs), specs[0].sim)
    got = compiled.run_batch_compiled(build_system(specs), specs[0].sim)
    assert any(t < specs[0].sim.t_final for t in want.final_time)  # the scene exercises early stops
    _metrics_agree(want, got)
    for b in range(len(specs)):
        rows = want.result.rows(b)
        np.testing.assert_allclose(got.result.states[rows, b], want.result.states[rows, b], rtol=1e-9, atol=1e-12)


def test_failed_points_match_numpy():
    """A point whose step is unstable (step doubling) and one that overflows fail with the same reason and time."""
    text = """
name: stiff
plant: {type: point_mass_1d}
controller:
  goal: [0.0]
  terms: [{type: pd_goal, kp: 1.0, kd: 0.6}]
initial: {x: 1.0, v: 0.0}
sim: {t_final: 5.0, dt: 0.05}
"""
    base = spec_from_yaml(text)
    gains = [1.0, 4.0e3, 1.0e6, 1.0e300]
    specs = [base.model_copy(update={"controller": base.controller.model_copy(update={"terms": [
        base.controller.terms[0].model_copy(update={"kp": k})]})}) for k in gains]
    want = run_numpy(build_system(specs), base.sim)
    got = compiled.run_batch_compiled(build_system(specs), base.sim)
    assert want.status.count("failed") >= 2
    _metrics_agree(want, got)


def test_same_point_same_bits_in_any_batch():
    """Determinism: a point's metrics do not depend on the batch it is integrated in (workers, chunking)."""
    starts = [(0.1 * k, 0.05 * k) for k in range(9)]
    alone = compiled.run_batch_compiled(build_system(_batch(SCENE, starts[4:5])), spec_from_yaml(SCENE).sim, [])
    together = compiled.run_batch_compiled(build_system(_batch(SCENE, starts)), spec_from_yaml(SCENE).sim, [])
    for name, values in alone.metrics.items():
        np.testing.assert_array_equal(np.asarray(together.metrics[name])[4:5], values, err_msg=name)


def test_one_compile_serves_chunks_of_one_structure():
    """Another chunk of the same structure (other parameter values) reuses the program."""
    compiled.run_batch_compiled(build_system(_batch(SCENE, [(0.0, 0.0), (0.0, 1.0)])), spec_from_yaml(SCENE).sim)
    programs = dict(compiled._PROGRAMS)
    other = SCENE.replace("xi: 1.0", "xi: 2.0").replace("eta: 0.5", "eta: 0.7")
    compiled.run_batch_compiled(build_system(_batch(other, [(0.5, 0.0), (0.0, -1.0)])), spec_from_yaml(other).sim)
    assert dict(compiled._PROGRAMS) == programs  # the same programs, none compiled (nor dropped)


def test_a_process_keeps_a_bounded_number_of_programs_and_frees_the_others(monkeypatch):
    """Every loaded executable holds hundreds of memory mappings: a process that kept every program aborted
    at Linux's map limit after ~190 (`pfnav power`). The least recently used are dropped, and freed."""
    import gc
    import weakref

    monkeypatch.setattr(compiled, "PROGRAMS_KEPT", 2)
    monkeypatch.setattr(compiled, "_PROGRAMS", type(compiled._PROGRAMS)())
    system, sim = build_system(_batch(SCENE, [(0.0, 0.0), (0.0, 1.0)])), spec_from_yaml(SCENE).sim
    sim = sim.model_copy(update={"t_final": 1.0})
    first = compiled.run_batch_compiled(system, sim, [])
    oldest = weakref.ref(next(iter(compiled._PROGRAMS.values())))
    for keep in ([0], [0, 1]):  # the number of kept rows is part of a program's structure
        compiled.run_batch_compiled(system, sim, keep)
    assert len(compiled._PROGRAMS) == 2
    gc.collect()
    assert oldest() is None  # dropped and freed (its executable with it)
    again = compiled.run_batch_compiled(system, sim, [])  # the dropped structure, compiled (or read) again
    for name, values in first.metrics.items():
        np.testing.assert_array_equal(again.metrics[name], values, err_msg=name)


def test_auto_falls_back_to_numpy_for_a_component_not_written_for_jax(capsys, monkeypatch):
    specs = _batch(SCENE, [(0.0, 0.0)])
    system = build_system(specs)
    term = system.terms[0]

    class NumpyOnly:  # converts its input to numpy: cannot be traced
        name = term.name

        def __call__(self, t, state):
            return term(t, np.asarray(state))

    system.terms[0] = NumpyOnly()
    system.padded = None  # padding rebuilds from the specs, which would drop the substitute
    monkeypatch.delenv("PFNAV_ENGINE", raising=False)
    monkeypatch.setattr(simulate, "_FELL_BACK", set())  # the note is printed once per reason and process
    run = run_batch(system, specs[0].sim, [])
    assert "numpy engine" in capsys.readouterr().err
    want = run_numpy(build_system(specs), specs[0].sim, [])
    _metrics_agree(want, run, rtol=0)
    monkeypatch.setenv("PFNAV_ENGINE", "compiled")
    with pytest.raises(compiled.NotCompilable, match="is not written for jax"):
        run_batch(system, specs[0].sim, [])


def test_world_is_unchanged_by_tracing():
    """Tracing works on a copy: the built components keep their numpy arrays."""
    specs = _batch(SCENE, [(0.0, 0.0)])
    system = build_system(specs)
    compiled.run_batch_compiled(system, specs[0].sim, [])
    assert isinstance(system.terms[0].xi, np.ndarray) and isinstance(system.goal, np.ndarray)
    assert isinstance(World(plant=system.plant, goal=system.goal).goal, np.ndarray)


SWEEP = SCENE.replace("name: scene", "name: sweep") + """
sweep:
  grid:
    initial.y: [-1.0, -0.5, 0.0, 0.5, 1.0, 1.5]
  save_timeseries: none
"""


def test_sweep_after_a_compiled_run_in_this_process(tmp_path):
    """A process that already runs jax (``pfnav check``: single runs, then sweeps) starts its workers from a
    fork server (a fork would deadlock); the sweep's bytes are those of one worker's, and of the numpy engine's
    to 1e-9."""
    from pfnav.arrays import jax_started
    from pfnav.runner import run_config

    compiled.run_batch_compiled(build_system(_batch(SCENE, [(0.0, 0.0)])), spec_from_yaml(SCENE).sim, [])
    assert jax_started()
    config = tmp_path / "sweep.yaml"
    config.write_text(SWEEP)
    outs = {}
    for workers in (2, 1):
        outcome = run_config(config, [], tmp_path / f"w{workers}", False, workers, "process")
        assert not outcome.failure
        outs[workers] = (outcome.run_dir / "sweep.csv").read_bytes()
    assert outs[1] == outs[2]


def test_an_unusable_compile_cache_costs_one_warning_line(tmp_path):
    """A cache dir that cannot be written (here: under a regular file) is skipped with one line; the run is ok."""
    import subprocess
    import sys

    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    config = tmp_path / "scene.yaml"
    config.write_text(SCENE.replace("t_final: 30.0", "t_final: 1.0"))
    env = {**__import__("os").environ, "PFNAV_COMPILE_CACHE": str(blocker / "cache"), "PFNAV_ENGINE": "compiled"}
    done = subprocess.run([sys.executable, "-m", "pfnav.cli", "run", str(config), "--out", str(tmp_path / "out")],
                          capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    warnings = [line for line in done.stderr.splitlines() if "compile cache" in line]
    assert len(warnings) == 1 and warnings[0].startswith("warning:")


def test_a_second_process_reads_the_compile_cache_without_a_word(tmp_path):
    """The first run writes the persistent cache, the second reads it: nothing on stderr either time (jax
    warned on every read while a size limit was set without its `filelock` dependency)."""
    import subprocess
    import sys

    config = tmp_path / "scene.yaml"
    config.write_text(SCENE.replace("t_final: 30.0", "t_final: 1.0"))
    env = {**__import__("os").environ, "PFNAV_COMPILE_CACHE": str(tmp_path / "cache"), "PFNAV_ENGINE": "compiled"}
    for attempt in range(2):
        done = subprocess.run([sys.executable, "-m", "pfnav.cli", "run", str(config), "--out", str(tmp_path / "out"),
                               "--force"], capture_output=True, text=True, env=env)
        assert done.returncode == 0 and done.stderr == "", (attempt, done.stderr)
        assert any((tmp_path / "cache").iterdir())


def _ablation_params(kind):
    return [pytest.param(cls, ablation, id=f"{kind}:{name}.{ablation}") for name, cls in registered(kind).items()
            for ablation in cls.ablations]


@pytest.mark.parametrize(("cls", "ablation"), _ablation_params("plant"))
def test_every_plant_ablation_compiled(cls, ablation):
    """An ablated plant traces and agrees with numpy (`pfnav power` runs every ablation on the compiled path;
    one not written for jax would drop its whole run to the numpy engine)."""
    spec = cls.model_validate({**cls.example().model_dump(), "ablate": [ablation]})
    plant = spec.build([spec] * BATCH)
    state = RNG.uniform(0.5, 1.5, (BATCH, plant.n_states))
    control = RNG.normal(size=(BATCH, plant.n_controls))
    assert_close(under_jit(plant, lambda p, x, u: p.derivative(0.3, x, u), state, control),
                 plant.derivative(0.3, state, control), rtol=1e-10)


@pytest.mark.parametrize(("cls", "ablation"), _ablation_params("term"))
def test_every_term_ablation_compiled(cls, ablation):
    spec = cls.model_validate({**cls.example().model_dump(), "ablate": [ablation]})
    world = _world_for(spec)
    term = spec.build([spec] * BATCH, world)
    state = RNG.uniform(0.5, 1.5, (BATCH, world.plant.n_states))
    assert_close(under_jit(term, lambda f, x: f(0.2, x), state), term(0.2, state), rtol=1e-10)
