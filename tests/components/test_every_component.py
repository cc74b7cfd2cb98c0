"""One test over every registered component: build from its example, evaluate a batch, pickle it."""

import pickle

import numpy as np
import pytest

from pfnav.control.base import World
from pfnav.registry import registered

BATCH = 5
RNG = np.random.default_rng(0)


def _plant():
    from pfnav.plants.point_mass_1d import PointMass1DSpec

    return PointMass1DSpec().build([PointMass1DSpec()] * BATCH)


def _params(kind):
    return [pytest.param(cls, id=f"{kind}:{name}") for name, cls in registered(kind).items()]


def _same(a, b):
    np.testing.assert_array_equal(np.asarray(a), np.asarray(b))


@pytest.mark.parametrize("cls", _params("plant"))
def test_plant(cls):
    spec = cls.example()
    plant = spec.build([spec] * BATCH)
    state = RNG.uniform(0.5, 1.5, (BATCH, plant.n_states))
    control = RNG.normal(size=(BATCH, plant.n_controls))
    derivative = plant.derivative(0.0, state, control)
    assert derivative.shape == (BATCH, plant.n_states)
    assert plant.task_position(state).shape == (BATCH, len(plant.task_names))
    assert plant.jacobian(state).shape == (BATCH, len(plant.task_names), plant.n_controls)
    assert plant.outputs(state).shape == (BATCH, len(plant.output_names))
    _same(pickle.loads(pickle.dumps(plant)).derivative(0.0, state, control), derivative)


def _world_for(spec):
    plant_spec = getattr(spec, "example_plant", lambda: None)()
    if plant_spec is None:
        return World(plant=_plant(), goal=np.zeros((BATCH, 1)))
    from pfnav.obstacles.motion import StaticSpec
    from pfnav.obstacles.obstacle import Obstacle
    from pfnav.obstacles.shapes import CircleSpec

    plant = plant_spec.build([plant_spec] * BATCH)
    obstacles = [Obstacle("disc", CircleSpec(center=(0.0, 0.0), radius=0.3), StaticSpec())]
    # a spec may place the goal away from the disc (default: at its centre, the origin)
    goal = np.asarray(getattr(spec, "example_goal", (0.0,) * len(plant.task_names)), dtype=float)
    return World(plant=plant, goal=np.tile(goal, (BATCH, 1)), obstacles=obstacles)


@pytest.mark.parametrize("cls", _params("term"))
def test_term(cls):
    spec = cls.example()
    world = _world_for(spec)
    term = spec.build([spec] * BATCH, world)
    state = RNG.uniform(0.5, 1.5, (BATCH, world.plant.n_states))
    value = term(0.0, state)
    assert value.shape == (BATCH, world.plant.n_controls)
    _same(pickle.loads(pickle.dumps(term))(0.0, state), value)


@pytest.mark.parametrize("cls", _params("constraint"))
def test_constraint(cls):
    spec = cls.example()
    world = _world_for(spec)
    constraint = spec.build([spec] * BATCH, world)
    state = RNG.uniform(-1, 1, (BATCH, world.plant.n_states))
    assert constraint.margin(state).shape == (BATCH,)
    term = constraint.term()
    if term is not None:
        assert term(0.0, state).shape == (BATCH, world.plant.n_controls)
        _same(pickle.loads(pickle.dumps(term))(0.0, state), term(0.0, state))


@pytest.mark.parametrize("cls", _params("shape"))
def test_shape(cls):
    shape = cls.example().build()
    points = RNG.uniform(-3, 3, (BATCH, 2))
    distance = shape.signed_distance(points)
    normal = shape.normal(points)
    assert distance.shape == (BATCH,) and normal.shape == (BATCH, 2)
    np.testing.assert_allclose(np.linalg.norm(normal, axis=1), 1.0, atol=1e-6)
    # Stepping along the outward normal increases the signed distance.
    assert np.all(shape.signed_distance(points + 1e-3 * normal) > distance)
    _same(pickle.loads(pickle.dumps(shape)).signed_distance(points), distance)


@pytest.mark.parametrize("cls", _params("motion"))
def test_motion(cls):
    motion = cls.example().build()
    np.testing.assert_array_equal(motion.offset(0.0), np.zeros(2))
    assert motion.offset(1.5).shape == (2,)
    _same(pickle.loads(pickle.dumps(motion)).offset(1.5), motion.offset(1.5))
