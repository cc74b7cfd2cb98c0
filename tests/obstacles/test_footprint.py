"""The robot footprint as obstacle growth (shape `grown`): exact distances between the robot's disc and the
obstacle, and the simulator's `collided` / `min_clearance` become the disc's."""

import numpy as np
import pytest

from pfnav.obstacles.footprint import GrownSpec
from pfnav.spec.errors import SpecError
from pfnav.spec.model import validate_spec


def test_grown_circle_and_rectangle_distances_are_the_discs():
    disc = GrownSpec(shape={"type": "circle", "center": [1.0, 2.0], "radius": 0.5}, by=0.5)
    points = np.array([[1.0, 4.0], [1.0, 3.0], [1.0, 2.0]])
    np.testing.assert_allclose(disc.signed_distance(points), [1.0, 0.0, -1.0])
    box = GrownSpec(shape={"type": "rectangle", "xmin": -0.4, "xmax": 0.4, "ymin": -0.3, "ymax": 0.3}, by=0.5)
    # beside a side: the gap minus 0.5; off a corner: the distance to the corner minus 0.5 (rounded corner)
    np.testing.assert_allclose(box.signed_distance(np.array([[1.4, 0.0], [0.4 + 0.6, 0.3 + 0.8]])), [0.5, 0.5])
    np.testing.assert_allclose(box.center, [0.0, 0.0])


def test_a_robot_that_passes_closer_than_its_radius_collides():
    def run(by):
        spec = validate_spec({
            "name": "pass", "plant": {"type": "unicycle_dynamic"},
            "initial": {"x": -3.0, "y": 0.0, "vC": 1.0},
            "obstacles": [{"name": "disc", "shape": {
                "type": "grown", "by": by, "shape": {"type": "circle", "center": [0.0, 0.8], "radius": 0.5}}}],
            "sim": {"t_final": 6.0, "dt": 0.05}}, "test")
        from pfnav.analysis.metrics import point_metrics
        from pfnav.sim.simulate import simulate
        from pfnav.sim.system import build_system

        return point_metrics(simulate(build_system([spec]), spec.sim), 0)

    point, body = run(0.0), run(0.5)  # straight along y = 0, 0.3 m from the disc's edge
    assert not point["collided"] and point["min_clearance"] == pytest.approx(0.3, abs=1e-9)
    assert body["collided"] and body["min_clearance"] == pytest.approx(-0.2, abs=1e-9)


def test_bad_inner_shape_is_one_clear_error():
    data = {"name": "g", "plant": {"type": "unicycle_dynamic"}, "initial": {"x": -5.0},
            "obstacles": [{"shape": {"type": "grown", "by": 0.5, "shape": {"radius": 0.5}}}]}
    with pytest.raises(SpecError, match="shape spec with a `type`"):
        validate_spec(data, "cfg.yaml")
