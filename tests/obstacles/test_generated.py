"""Generated scenes (seeded, non-overlapping, clear of start and goal, sweepable) and segment/wall shapes."""

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from pfnav.cli import app
from pfnav.obstacles.segments import SegmentSpec, WallSpec
from pfnav.spec.errors import SpecError
from pfnav.spec.load import load_spec

SCENE = """name: lab/forest
plant: {type: point_mass_2d, damping: 1.0}
controller:
  goal: [8.0, 0.0]
  terms:
    - {type: khatib_attractive, name: goal, xi: 1.0}
    - {type: khatib_repulsive, name: avoid, eta: 0.5, d0: 0.6}
obstacles:
  - {name: wall, shape: {type: wall, points: [[4.0, 2.5], [4.0, 1.5]], thickness: 0.1}}
  - generate:
      count: 8
      region: {low: [1.0, -3.0], high: [7.0, 3.0]}
      shapes: [circle, rectangle, segment]
      radius: [0.2, 0.5]
      min_gap: 0.3
      keep_out: 0.8
      seed: 4
initial: {x: 0.0, y: 0.0}
sim: {t_final: 20.0, dt: 0.01}
"""


def test_segment_and_wall_distances_are_exact_capsules():
    segment = SegmentSpec(a=(0.0, 0.0), b=(2.0, 0.0), thickness=0.2)
    points = np.array([[1.0, 1.0], [3.0, 0.0], [-1.0, -1.0], [1.0, 0.05]])
    np.testing.assert_allclose(segment.signed_distance(points), [0.9, 0.9, np.sqrt(2) - 0.1, -0.05])
    np.testing.assert_allclose(segment.normal(points[:3]), [[0, 1], [1, 0], [-np.sqrt(0.5), -np.sqrt(0.5)]])
    wall = WallSpec(points=[(0.0, 0.0), (2.0, 0.0), (2.0, 2.0)], thickness=0.2)
    np.testing.assert_allclose(wall.signed_distance(np.array([[1.0, 1.0], [3.0, 1.0], [2.0, 3.0]])), [0.9, 0.9, 0.9])
    with pytest.raises(ValueError, match="two different end points"):
        SegmentSpec(a=(1.0, 1.0), b=(1.0, 1.0))
    with pytest.raises(ValueError):
        SegmentSpec(thickness=0.0)


def _scene(write_yaml, text=SCENE):
    return load_spec(write_yaml("scene.yaml", text))


def test_a_generated_scene_is_seeded_separated_and_clear_of_start_and_goal(write_yaml):
    spec = _scene(write_yaml)
    generated = [o for o in spec.obstacles if o.name.startswith("generated_")]
    assert len(generated) == 8 and {o.shape.type for o in generated} <= {"circle", "rectangle", "segment"}
    grid = np.stack(np.meshgrid(np.linspace(-4, 12, 321), np.linspace(-6, 6, 241)), -1).reshape(-1, 2)
    fields = [o.shape.signed_distance(grid) for o in spec.obstacles]
    for i in range(len(fields)):  # no grid point lies within min_gap / 2 of two obstacles at once
        for j in range(i + 1, len(fields)):
            assert not np.any((fields[i] < 0.15) & (fields[j] < 0.15)), (spec.obstacles[i].name, spec.obstacles[j].name)
    for point in ([0.0, 0.0], [8.0, 0.0]):
        assert min(o.shape.signed_distance(np.array([point]))[0] for o in spec.obstacles) >= 0.8
    again = _scene(write_yaml)
    assert [o.shape for o in again.obstacles] == [o.shape for o in spec.obstacles]
    other = _scene(write_yaml, SCENE.replace("seed: 4", "seed: 5"))
    assert [o.shape for o in other.obstacles] != [o.shape for o in spec.obstacles]


def test_an_impossible_scene_is_bad_input_naming_the_field(write_yaml):
    crowded = SCENE.replace("count: 8", "count: 400")
    with pytest.raises(SpecError, match=r"obstacles\[1\]\.generate`: placed only \d+ of 400"):
        _scene(write_yaml, crowded)
    with pytest.raises(SpecError, match=r"obstacles\[1\]\.generate`.*radius"):
        _scene(write_yaml, SCENE.replace("radius: [0.2, 0.5]", "radius: [0.5, 0.2]"))


def test_a_sweep_over_seeds_draws_a_scene_per_point_and_records_it(tmp_path, write_yaml, monkeypatch):
    # the numpy engine: each seed's mix of shapes is a structure of its own, and seven compiles (~50 s cold)
    # would test the engine, which tests/sim does; this test is about the scenes and what is recorded
    monkeypatch.setenv("PFNAV_ENGINE", "numpy")
    sweep = SCENE.replace("t_final: 20.0", "t_final: 2.0") + (
        "sweep:\n  grid:\n    obstacles[1].generate.seed: [1, 2, 3]\n    obstacles[1].generate.count: [2, 6]\n")
    result = CliRunner().invoke(app, ["run", str(write_yaml("sweep.yaml", sweep)), "--out", str(tmp_path), "--workers",
                                      "1"])
    assert result.exit_code == 0, result.output
    header = (tmp_path / "lab" / "forest" / "sweep.csv").read_text().splitlines()[0].split(",")
    distances = [c for c in header if c.startswith("obstacle_min_distance.generated_")]
    assert len(distances) == 6  # the union of the groups' obstacles: up to 6 generated ones
    single = CliRunner().invoke(app, ["run", str(write_yaml("one.yaml", SCENE.replace("t_final: 20.0",
                                                                                       "t_final: 2.0"))),
                                      "--out", str(tmp_path / "one")])
    assert single.exit_code == 0, single.output
    recorded = yaml.safe_load((tmp_path / "one" / "lab" / "forest" / "config.yaml").read_text())
    assert len(recorded["obstacles"]) == 9 and "generate" not in recorded["obstacles"][1]


FOOTPRINT = """name: lab/disc
robot: {radius: 0.3}
plant: {type: point_mass_2d, damping: 1.0}
controller:
  goal: [4.0, 0.0]
  terms:
    - {type: khatib_attractive, name: goal, xi: 1.0}
    - {type: khatib_repulsive, name: avoid, eta: 0.05, d0: 0.3}
obstacles:
  - {name: rock, shape: {type: circle, center: [2.0, 0.25], radius: 0.4}}
initial: {x: 0.0, y: 0.0}
sim: {t_final: 8.0, dt: 0.01}
"""


def test_the_robot_footprint_grows_every_obstacle_for_metrics_and_terms(tmp_path, write_yaml):
    disc = load_spec(write_yaml("disc.yaml", FOOTPRINT))
    (rock,) = disc.obstacles
    assert rock.shape.type == "grown" and rock.shape.by == 0.3 and rock.shape.shape.radius == 0.4
    explicit = FOOTPRINT.replace("robot: {radius: 0.3}\n", "").replace(
        "shape: {type: circle, center: [2.0, 0.25], radius: 0.4}",
        "shape: {type: grown, by: 0.3, shape: {type: circle, center: [2.0, 0.25], radius: 0.4}}")
    out = tmp_path / "out"
    for name, text in (("a.yaml", FOOTPRINT), ("b.yaml", explicit.replace("lab/disc", "lab/grown"))):
        assert CliRunner().invoke(app, ["run", str(write_yaml(name, text)), "--out", str(out)]).exit_code == 0
    a, b = ((out / "lab" / n / "metrics.json").read_text() for n in ("disc", "grown"))
    assert a == b  # the same run: metrics and terms see the robot's disc
    recorded = yaml.safe_load((out / "lab" / "disc" / "config.yaml").read_text())
    assert "robot" not in recorded and recorded["obstacles"][0]["shape"]["type"] == "grown"
    point = load_spec(write_yaml("point.yaml", FOOTPRINT.replace("robot: {radius: 0.3}\n", "")))
    assert point.obstacles[0].shape.type == "circle"
    with pytest.raises(SpecError, match="inside obstacle 'rock'"):  # the start within the robot's radius
        load_spec(write_yaml("close.yaml", FOOTPRINT.replace("initial: {x: 0.0", "initial: {x: 1.35")))
    with pytest.raises(SpecError, match=r"`robot.radius`: expected a positive number"):
        load_spec(write_yaml("bad.yaml", FOOTPRINT.replace("radius: 0.3}", "radius: -1}")))


def test_the_schema_accepts_generate_entries_and_the_robot():
    import json
    import re

    result = CliRunner().invoke(app, ["schema"])
    assert result.exit_code == 0
    document = json.loads(result.stdout)
    assert document["properties"]["robot"]["required"] == ["radius"]
    (_, generated) = document["properties"]["obstacles"]["items"]["anyOf"]
    assert generated["properties"]["generate"] == {"$ref": "#/$defs/GenerateSpec"}
    for name in set(re.findall(r'"#/\$defs/(\w+)"', result.stdout)):  # every reference resolves
        assert name in document["$defs"], name
