"""The boundary loop's arc coordinate, and the LAC direction built on it against the solved eq 8 field."""

import numpy as np
import pytest

from pfnav.fields.boundary import boundary_loop
from pfnav.fields.flowlines import make_band, normal_field, tangent_field
from pfnav.obstacles.shapes import CircleSpec, RectangleSpec

RECT = RectangleSpec(xmin=0.6, xmax=6.0, ymin=0.8, ymax=1.2)


def test_rectangle_offset_loop_length_and_orientation():
    loop = boundary_loop(RECT, 0.15, 0.01)
    assert loop.length == pytest.approx(2 * (5.4 + 0.4) + 2 * np.pi * 0.15, rel=1e-4)  # rounded corners
    np.testing.assert_allclose(RECT.signed_distance(loop.points), 0.15, atol=2e-4)  # chords of the corner arcs
    area = 0.5 * np.sum(loop.points[:, 0] * np.roll(loop.points[:, 1], -1) - np.roll(loop.points[:, 0], -1)
                        * loop.points[:, 1])
    assert area > 0  # counter-clockwise
    np.testing.assert_allclose(np.sum(loop.normals * loop.tangents, axis=1), 0.0, atol=1e-9)


@pytest.mark.parametrize("shape", [RECT, CircleSpec(center=(1.0, 2.0), radius=0.5)])
def test_coordinate_round_trip_and_normal_lines(shape):
    loop = boundary_loop(shape, 0.15, 0.01)
    s = loop.coordinate(shape, loop.points)
    ds = np.angle(np.exp(2j * np.pi * (s - loop.s) / loop.length)) * loop.length / (2 * np.pi)
    assert np.abs(ds).max() < 1e-3
    # every point of a normal line maps to the same foot
    moved = loop.points + 0.1 * loop.normals
    assert np.all(loop.index(shape, moved) == loop.index(shape, loop.points))


def test_turned_normal_is_the_solved_eq8_field_away_from_the_cuts():
    """Q_t of eq 8 (solved, xi_r = (1.5, 0.8), xi_n = (3, 1.2)) equals Q_n turned by +-90 deg with the sign
    of the arc from xi_n to xi_r, at band points more than 5 cells from both flow lines and the corners."""
    band = make_band(RECT.signed_distance, (0.6, 6.0, 0.8, 1.2), 0.3, 0.02)
    normal = normal_field(band)
    tangent, _, _ = tangent_field(band, normal, (1.5, 0.8), (3.0, 1.2))
    loop = boundary_loop(RECT, 0.15, 0.01)
    xs = np.linspace(0.8, 5.8, 60)
    points = np.concatenate([np.stack([xs, np.full_like(xs, y)], 1) for y in (0.6, 0.7, 1.3, 1.4)])
    points = points[(np.abs(points[:, 0] - 1.5) > 0.1) & (np.abs(points[:, 0] - 3.0) > 0.1)]
    _, qn, _ = normal.evaluate(points)
    _, qt_solved, _ = tangent.evaluate(points)
    k = loop.index(RECT, points)
    r, n = loop.nearest((1.5, 0.8)), loop.nearest((3.0, 1.2))
    sign = np.where((k - n) % loop.size < (r - n) % loop.size, 1, -1)
    qt = sign[:, None] * np.stack([-qn[:, 1], qn[:, 0]], axis=1)
    assert np.min(np.sum(qt * qt_solved, axis=1)) > 0.99
