import numpy as np
import pytest

from pfnav.heading.fields import fig2_readings
from pfnav.heading.parameters import PAPER_NLAD
from pfnav.heading.sensors import SensorRingSpec, cone_readings
from pfnav.obstacles.motion import LinearSpec, StaticSpec
from pfnav.obstacles.obstacle import Obstacle
from pfnav.obstacles.shapes import CircleSpec, PolygonSpec, RectangleSpec

RING = SensorRingSpec()


def disc(radius=0.1, motion=None):
    return Obstacle("pole", CircleSpec(center=(0.0, 0.0), radius=radius), motion or StaticSpec())


@pytest.mark.parametrize("radius", [0.1, 0.5])
def test_disc_straight_ahead_matches_fig2_readings(radius):
    d = np.array([0.1, 0.3, 0.65, 1.2])
    position = np.stack([-(d + RING.robot_radius + radius), np.zeros_like(d)], axis=1)
    psi, reading = cone_readings(position, np.zeros(len(d)), [disc(radius)], 0.0, RING)
    np.testing.assert_allclose(reading, fig2_readings(d, PAPER_NLAD, obstacle_radius=radius), atol=1e-12)
    np.testing.assert_allclose(psi[:, 0], 0.0, atol=1e-12)
    assert psi.shape == reading.shape == (4, 10)


def test_layouts():
    np.testing.assert_allclose(RING.directions_deg, np.arange(10) * 36.0)
    front = SensorRingSpec(count=5, arc_deg=180.0)
    np.testing.assert_allclose(front.directions_deg, [-90, -45, 0, 45, 90])
    np.testing.assert_allclose(SensorRingSpec(angles_deg=(0.0, 90.0)).angles, [0.0, np.pi / 2])
    assert SensorRingSpec(count=1, arc_deg=90.0).directions_deg.tolist() == [0.0]


def test_bearing_stays_on_the_obstacle_while_axis_turns_with_the_robot():
    position = np.array([[-1.0, 0.0], [-1.0, 0.0]])
    phi = np.array([0.0, 0.3])  # obstacle 0.3 rad off the axis: still inside the central cone
    bearing, d_b = cone_readings(position, phi, [disc()], 0.0, RING.model_copy(update={"virtual_direction": "bearing"}))
    axis, d_a = cone_readings(position, phi, [disc()], 0.0, RING)
    np.testing.assert_allclose(bearing[:, 0], 0.0, atol=1e-12)
    np.testing.assert_allclose(axis[:, 0], phi)
    np.testing.assert_allclose(d_b, d_a)
    assert np.isclose(d_b[0, 0], d_b[1, 0]) and np.isinf(d_b[0, 1:]).all()


def test_traced_shapes_agree_with_exact_circle():
    """A 64-gon inscribed in the disc (sphere tracing) reads like the disc (exact) within the chord gap."""
    angles = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    polygon = Obstacle("ngon", PolygonSpec(vertices=[(0.3 * np.cos(a), 0.3 * np.sin(a)) for a in angles]),
                       StaticSpec())
    position = np.array([[-1.2, 0.0], [-0.9, 0.4]])
    phi = np.array([0.0, -0.5])
    _, exact = cone_readings(position, phi, [disc(0.3)], 0.0, RING.model_copy(update={"n_rays": 61}))
    _, traced = cone_readings(position, phi, [polygon], 0.0, RING.model_copy(update={"n_rays": 61}))
    finite = np.isfinite(exact)
    np.testing.assert_array_equal(finite, np.isfinite(traced))
    np.testing.assert_allclose(traced[finite], exact[finite], atol=5e-3)


def test_wall_and_moving_disc_and_range():
    wall = Obstacle("wall", RectangleSpec(xmin=0.0, xmax=0.2, ymin=-5, ymax=5), StaticSpec())
    _, d = cone_readings(np.array([[-1.0, 0.0]]), np.array([0.0]), [wall], 0.0, RING)
    assert d[0, 0] == pytest.approx(0.8, abs=1e-5)  # 1 m to the wall minus R
    moving = disc(motion=LinearSpec(velocity_xy=(0.5, 0.0)))
    _, d = cone_readings(np.array([[-1.0, 0.0]]), np.array([0.0]), [moving], 2.0, RING)
    assert d[0, 0] == pytest.approx(2.0 - 0.1 - 0.2)
    short = RING.model_copy(update={"max_range": 0.5})
    _, d = cone_readings(np.array([[-1.0, 0.0]]), np.array([0.0]), [disc()], 0.0, short)
    assert np.isinf(d).all()
