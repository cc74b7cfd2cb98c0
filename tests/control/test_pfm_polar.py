"""Eqs 26-27 (PFM in polar form) on the heading robot equal the Cartesian damped point mass of eqs 9-10
under the same Khatib force: the two are one system in two coordinate charts."""

import numpy as np

from pfnav.sim.simulate import simulate
from pfnav.sim.system import build_system
from pfnav.spec.model import validate_spec

SCENE = {
    "obstacles": [{"name": "pole", "shape": {"type": "circle", "center": [0.0, 0.0], "radius": 0.1}}],
    "sim": {"t_final": 3.0, "dt": 1e-3, "record_dt": 0.01},
}
GAINS = {"xi": 1.0, "eta": 0.02, "d0": 0.5}


def test_polar_form_matches_cartesian_point_mass():
    cartesian = validate_spec({
        "name": "cartesian", **SCENE,
        "plant": {"type": "point_mass_2d", "damping": 0.8},
        "controller": {"goal": [1.5, 0.0], "terms": [{"type": "khatib_attractive", "xi": 1.0},
                                                     {"type": "khatib_repulsive", "eta": 0.02, "d0": 0.5}]},
        "initial": {"x": -1.0, "y": 0.3, "vx": 0.6, "vy": 0.0},
    }, "test")
    polar = validate_spec({
        "name": "polar", **SCENE,
        "plant": {"type": "heading_robot"},
        "controller": {"goal": [1.5, 0.0], "terms": [
            {"type": "pfm_heading", "name": "heading", "law": "polar", **GAINS},
            {"type": "pfm_speed", "name": "speed", "kd": 0.8, **GAINS},
        ]},
        "initial": {"x": -1.0, "y": 0.3, "phi": 0.0, "v": 0.6},
    }, "test")
    a = simulate(build_system([cartesian]), cartesian.sim)
    b = simulate(build_system([polar]), polar.sim)
    assert np.all(b.states[:, 0, 3] > 0.05)  # eq 26 holds for v > 0 only
    np.testing.assert_allclose(b.task_position[:, 0], a.task_position[:, 0], atol=1e-8)
