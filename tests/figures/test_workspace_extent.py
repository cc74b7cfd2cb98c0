"""workspace_path without an extent frames the scene: the path, the target and every obstacle."""

import numpy as np

from pfnav.figures.workspace import _inside, scene_extent


def test_scene_extent_holds_the_path_the_target_and_the_obstacles():
    config = {"controller": {"goal": [10.0, 0.0]},
              "obstacles": [{"shape": {"type": "circle", "center": [3.0, 4.0], "radius": 1.0}},
                            {"shape": {"type": "wall", "points": [[6.0, -3.0], [7.0, -3.0]], "thickness": 0.2}},
                            {"shape": {"type": "rectangle", "xmin": -2.0, "xmax": -1.0, "ymin": 0.0, "ymax": 1.0}}]}
    x, y = np.linspace(0.0, 8.0, 20), np.zeros(20)
    xmin, xmax, ymin, ymax = scene_extent(config, x, y, margin=0.0)
    assert (xmin, xmax, ymin, ymax) == (-2.0, 10.0, -3.1, 5.0)
    assert _inside(scene_extent(config, x, y), x, y)
    assert not _inside((0.0, 5.0, -1.0, 1.0), x, y)  # a given extent the path leaves is noted on the figure
