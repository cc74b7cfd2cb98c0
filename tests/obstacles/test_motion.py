"""Obstacle motion laws: analytic velocities agree with the offsets; the waypoints path."""

import numpy as np
import pytest

from pfnav.obstacles.motion import CircularSpec, LinearSpec, WaypointsSpec
from pfnav.spec.errors import SpecError


def _difference(motion, t, step=1e-6):
    return (motion.offset(t + step) - motion.offset(t - step)) / (2 * step)


@pytest.mark.parametrize("motion", [
    LinearSpec(velocity_xy=(0.6, -0.2)),
    CircularSpec(pivot=(1.0, -2.0), angular_speed=0.3, reference=(4.0, 2.0)),
    WaypointsSpec(waypoints=[(0.0, 0.0), (3.0, 0.0), (3.0, 4.0)], speed=0.5, loop=True),
])
def test_velocity_is_the_rate_of_the_offset(motion):
    for t in (0.3, 2.7, 11.1, 23.9):
        np.testing.assert_allclose(motion.velocity(t), _difference(motion, t), atol=1e-6)


def test_circular_keeps_its_radius_and_speed():
    motion = CircularSpec(pivot=(0.0, 0.0), angular_speed=0.1, reference=(0.0, 6.0))
    for t in np.linspace(0, 60, 7):
        assert np.linalg.norm(np.array([0.0, 6.0]) + motion.offset(t)) == pytest.approx(6.0)
        assert np.linalg.norm(motion.velocity(t)) == pytest.approx(0.6)


def test_waypoints_piecewise_linear_at_the_given_speed():
    # 3 m along +x then 4 m along +y at 0.5 m/s: corners at t = 6 s and t = 14 s.
    path = [(1.0, 1.0), (4.0, 1.0), (4.0, 5.0)]
    once = WaypointsSpec(waypoints=path, speed=0.5)
    np.testing.assert_allclose(once.offset(0.0), [0.0, 0.0])
    np.testing.assert_allclose(once.offset(2.0), [1.0, 0.0])
    np.testing.assert_allclose(once.offset(6.0), [3.0, 0.0])
    np.testing.assert_allclose(once.offset(10.0), [3.0, 2.0])
    np.testing.assert_allclose(once.velocity(3.0), [0.5, 0.0])
    np.testing.assert_allclose(once.velocity(7.0), [0.0, 0.5])
    # not looping: it stays at the last waypoint, at rest
    np.testing.assert_allclose(once.offset(14.0), [3.0, 4.0])
    np.testing.assert_allclose(once.offset(100.0), [3.0, 4.0])
    np.testing.assert_allclose(once.velocity(100.0), [0.0, 0.0])
    # looping: the closing leg (4, 5) -> (1, 1) is 5 m, so one lap of 12 m takes 24 s
    loop = WaypointsSpec(waypoints=path, speed=0.5, loop=True)
    np.testing.assert_allclose(loop.offset(19.0), [1.5, 2.0])  # halfway down the closing leg
    np.testing.assert_allclose(loop.velocity(19.0), [-0.3, -0.4])
    np.testing.assert_allclose(loop.offset(24.0 + 10.0), once.offset(10.0), atol=1e-12)
    # constant speed everywhere on a lap
    for t in np.linspace(0.1, 47.9, 40):
        assert np.linalg.norm(loop.velocity(t)) == pytest.approx(0.5)


def test_waypoints_drive_an_obstacle_in_a_simulation(tmp_path):
    from pfnav.spec.model import validate_spec

    spec = validate_spec({
        "name": "w", "plant": {"type": "unicycle_dynamic"},
        "obstacles": [{"name": "box", "shape": {"type": "circle", "center": [5.0, 5.0], "radius": 0.5},
                       "motion": {"type": "waypoints", "waypoints": [[5.0, 5.0], [5.0, 9.0]], "speed": 2.0}}],
        "sim": {"t_final": 1.0, "dt": 0.1}}, "test")
    from pfnav.sim.system import build_system

    obstacle = build_system([spec]).obstacles[0]
    assert obstacle.signed_distance(np.array([[5.0, 9.0]]), 2.0)[0] == pytest.approx(-0.5)


@pytest.mark.parametrize("bad", [
    {"waypoints": [[0.0, 0.0]], "speed": 1.0},
    {"waypoints": [[0.0, 0.0], [0.0, 0.0]], "speed": 1.0},
    {"waypoints": [[0.0, 0.0], [1.0, 0.0]], "speed": 0.0},
])
def test_bad_waypoints_are_one_clear_error(bad):
    from pfnav.spec.model import validate_spec

    data = {"name": "w", "plant": {"type": "unicycle_dynamic"},
            "obstacles": [{"shape": {"type": "circle", "center": [5.0, 5.0]}, "motion": {"type": "waypoints", **bad}}]}
    with pytest.raises(SpecError, match="waypoints|speed"):
        validate_spec(data, "cfg.yaml")


def test_linear_from_speed_and_heading_and_circular_phase():
    polar = LinearSpec(speed=0.75, heading=np.pi / 3)
    np.testing.assert_allclose(polar.velocity(0.0), [0.375, 0.75 * np.sqrt(3) / 2])
    np.testing.assert_allclose(polar.offset(2.0), 2.0 * polar.velocity(0.0))
    with pytest.raises(ValueError, match="not both"):
        LinearSpec(velocity_xy=(1.0, 0.0), speed=1.0, heading=0.0)
    with pytest.raises(ValueError, match="together"):
        LinearSpec(speed=1.0)
    # a quarter-turn phase starts the orbit a quarter further round: (6, 0) -> (0, 6) at t = 0
    turned = CircularSpec(pivot=(0.0, 0.0), angular_speed=0.1, reference=(6.0, 0.0), phase=np.pi / 2)
    np.testing.assert_allclose(np.array([6.0, 0.0]) + turned.offset(0.0), [0.0, 6.0], atol=1e-12)
    np.testing.assert_allclose(turned.velocity(0.0), [-0.6, 0.0], atol=1e-12)


def test_epoch_places_the_obstacle_at_its_spec_at_that_time():
    line = LinearSpec(speed=0.5, heading=np.pi / 2, epoch=4.0)
    np.testing.assert_allclose(line.offset(4.0), [0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(line.offset(0.0), [0.0, -2.0], atol=1e-15)
    orbit = CircularSpec(pivot=(0.0, 0.0), angular_speed=0.1, reference=(6.0, 0.0), phase=0.3, epoch=5.0)
    np.testing.assert_allclose(np.array([6.0, 0.0]) + orbit.offset(5.0), 6 * np.array([np.cos(0.3), np.sin(0.3)]))


def test_batched_paths_have_one_row_per_point():
    from pfnav.sim.batch import FieldBatch

    spec = CircularSpec(pivot=(0.0, 0.0), angular_speed=0.1, reference=(6.0, 0.0))
    batch = FieldBatch(spec, 3, {"angular_speed": np.array([0.1, -0.1, 0.0]), "phase": np.array([0.0, 0.0, 1.0])})
    path = spec.build(batch)
    assert path.offset(2.0).shape == (3, 2) and path.velocity(2.0).shape == (3, 2)
    for k in range(3):
        single = batch[k]
        np.testing.assert_allclose(path.offset(2.0)[k], single.offset(2.0), atol=1e-15)
        np.testing.assert_allclose(path.velocity(2.0)[k], single.velocity(2.0), atol=1e-15)
