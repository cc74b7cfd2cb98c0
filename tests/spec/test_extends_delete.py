"""`extends:` with `null`: a child deletes an inherited key (Hydra's ~key), e.g. its base's sweep grid."""

from pfnav.spec.load import load_raw
from pfnav.spec.model import validate_spec

BASE = """
plant: {type: point_mass_1d, mass: 2.0}
controller: {goal: [0.0], terms: [{type: pd_goal, kp: 1.0, kd: 0.6}]}
initial: {x: 1.0}
sim: {t_final: 1.0, dt: 0.01, record_dt: 0.1}
sweep:
  grid:
    controller.terms[0].kd: [0.2, 0.4]
"""


def test_null_deletes_an_inherited_key(write_yaml):
    write_yaml("base.yaml", BASE)
    child = write_yaml("child.yaml", """
extends: base.yaml
plant: {mass: null}
sim: {record_dt: null}
sweep:
  grid: null
  zip: {initial.x: [0.5, 1.5, 2.0]}
""")
    data, _ = load_raw(child)
    assert "grid" not in data["sweep"] and data["sweep"]["zip"] == {"initial.x": [0.5, 1.5, 2.0]}
    spec = validate_spec(data, str(child))
    assert spec.plant.mass == 1.0  # back to the default
    assert spec.sim.record_dt is None and spec.sim.dt == 0.01  # siblings are kept
    assert spec.sweep.paths == ["initial.x"]


def test_null_deletes_a_whole_section(write_yaml):
    write_yaml("base.yaml", BASE)
    child = write_yaml("child.yaml", "extends: base.yaml\nsweep: null\n")
    data, _ = load_raw(child)
    assert "sweep" not in data
    assert validate_spec(data, str(child)).sweep is None


def test_a_null_for_a_key_no_base_has_is_refused(write_yaml):
    """A misspelt deletion (`gird: null`) used to pass silently, keeping the grid it meant to delete."""
    import pytest

    from pfnav.spec.errors import SpecError

    write_yaml("base.yaml", BASE)
    child = write_yaml("child.yaml", "extends: base.yaml\nsweep: {gird: null}\n")
    with pytest.raises(SpecError) as info:
        load_raw(child)
    assert str(info.value) == (f"{child}: field `sweep.gird`: `null` deletes an inherited key, but the bases "
                               "(base.yaml) have no `sweep.gird`")
    middle = write_yaml("middle.yaml", "extends: base.yaml\nplant: {mass: 3.0}\n")
    top = write_yaml("top.yaml", "extends: middle.yaml\nplant: {mas: null}\n")
    with pytest.raises(SpecError, match=r"`plant.mas`: .* the bases \(base.yaml, middle.yaml\) have no `plant.mas`"):
        load_raw(top)
    assert middle.exists()
    alone = write_yaml("alone.yaml", BASE + "description: null\n")  # no base: null is the default
    assert "description" not in load_raw(alone)[0]
