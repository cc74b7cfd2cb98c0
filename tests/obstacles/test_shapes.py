"""Obstacle shapes: a rectangle by centre, sides and angle; tuple elements as batch fields."""

import numpy as np
import pytest

from pfnav.obstacles.shapes import RectangleSpec
from pfnav.sim.batch import FieldBatch, with_values
from pfnav.spec.errors import SpecError
from pfnav.spec.model import validate_spec


def test_turned_rectangle_distances_are_in_its_own_frame():
    box = RectangleSpec(center=(1.0, 2.0), size=(2.0, 1.0), angle=np.pi / 2)  # long side along y
    points = np.array([[1.0, 2.0 + 1.0 + 0.3], [1.0 + 0.5 + 0.2, 2.0], [1.0, 2.0]])
    np.testing.assert_allclose(box.signed_distance(points), [0.3, 0.2, -0.5], atol=1e-12)
    np.testing.assert_allclose(box.corners()[0], [1.5, 1.0], atol=1e-12)
    edges = RectangleSpec(xmin=0.0, xmax=2.0, ymin=1.5, ymax=2.5)
    same = RectangleSpec(center=(1.0, 2.0), size=(2.0, 1.0))
    grid = np.random.default_rng(0).uniform(-3, 5, (50, 2))
    np.testing.assert_allclose(edges.signed_distance(grid), same.signed_distance(grid), atol=1e-12)


def test_rectangle_by_edges_or_by_centre_not_both():
    data = {"name": "r", "plant": {"type": "unicycle_dynamic"}, "initial": {"x": -5.0},
            "obstacles": [{"shape": {"type": "rectangle", "center": [0.0, 0.0], "size": [1.0, 1.0], "xmin": -1.0}}]}
    with pytest.raises(SpecError, match="not both"):
        validate_spec(data, "cfg.yaml")


def test_tuple_elements_are_batch_fields():
    spec = RectangleSpec(center=(1.0, 2.0), size=(2.0, 1.0))
    batch = FieldBatch(spec, 2, {"center[1]": np.array([0.0, 5.0]), "size[0]": np.array([1.0, 3.0])})
    np.testing.assert_allclose(batch.stacked_values("center"), [[1.0, 0.0], [1.0, 5.0]])
    geometry = spec.build(batch)
    np.testing.assert_allclose(geometry.half, [[0.5, 0.5], [1.5, 0.5]])
    assert with_values(spec, {"center[0]": 7.0}).center == (7.0, 2.0)
    assert batch[1].center == (1.0, 5.0) and batch[1].size == (3.0, 1.0)
