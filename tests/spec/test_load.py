"""Spec loading: extends chains, --set overrides, and every class of bad input (one paragraph, names the field)."""

import pytest

from pfnav.spec.errors import SpecError
from pfnav.spec.load import load_raw, load_spec, parse_path

BASE = """
plant: {type: point_mass_1d, mass: 1.0}
controller:
  goal: [0.0]
  terms: [{type: pd_goal, name: goal, kp: 1.0, kd: 0.6}]
initial: {x: 1.0}
sim: {t_final: 1.0, dt: 0.01}
"""


def test_extends_chain_deep_merges(write_yaml):
    write_yaml("base.yaml", BASE)
    write_yaml("mid.yaml", "extends: base.yaml\nsim: {t_final: 2.0}\n")
    leaf = write_yaml("leaf.yaml", "extends: mid.yaml\nplant: {mass: 3.0}\n")
    spec = load_spec(leaf)
    assert spec.sim.t_final == 2.0 and spec.sim.dt == 0.01  # merged, not replaced
    assert spec.plant.mass == 3.0 and spec.plant.type == "point_mass_1d"
    assert spec.name == "leaf"


def test_extends_cycle_is_rejected(write_yaml):
    write_yaml("a.yaml", "extends: b.yaml\n")
    b = write_yaml("b.yaml", "extends: a.yaml\n")
    with pytest.raises(SpecError, match="cycle"):
        load_spec(b)


def test_name_defaults_to_path_under_configs(write_yaml):
    path = write_yaml("configs/paper_x/exp.yaml", BASE)
    assert load_spec(path).name == "paper_x/exp"


def test_overrides_parse_yaml_values_and_indices(write_yaml):
    path = write_yaml("e.yaml", BASE)
    spec = load_spec(path, ["sim.t_final=30", "plant.mass=2", "controller.terms[0].kd=1.5"])
    assert spec.sim.t_final == 30.0 and spec.plant.mass == 2.0 and spec.controller.terms[0].kd == 1.5
    quoted = load_spec(path, ['sweep={grid: {"controller.terms[0].kd": [1, 2]}}', "description=a [b"])
    assert quoted.sweep.grid == {"controller.terms[0].kd": [1, 2]} and quoted.description == "a [b"


@pytest.mark.parametrize(
    "override, expected",
    [
        ("sim.t_finl=3", "sim.t_finl"),
        ("controller.terms[4].kd=1", "`controller.terms[4]`: index 4 out of range (the list has 1 item)"),
        ("sim.t_final", "expected PATH=VALUE"),
        ("plant.mass.x=1", "is a value, not a mapping"),
        ("a..b=1", "malformed field path"),
        # a list or mapping that is not YAML is reported, not passed on as a string
        ("plant.mass=[1,", "override of `plant.mass`: the value '[1,' is not valid YAML"),
        ("sweep={grid: {constraints[0].ppc.width: [1, 2]}}", 'quote keys holding [ ] , such as "constraints[0]'),
    ],
)
def test_bad_overrides_name_the_path(write_yaml, override, expected):
    path = write_yaml("e.yaml", BASE)
    with pytest.raises(SpecError) as info:
        load_spec(path, [override])
    assert expected in str(info.value)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("plant: {type: point_mass_1d, mass: -1}", "`plant.mass`: Input should be greater than 0 (got -1)"),
        ("plant: {type: point_mass_1dd}", "unknown type 'point_mass_1dd'; expected one of"),
        ("plant: {type: point_mas_1d}", "Did you mean 'point_mass_1d'?"),
        ("plant: {type: pd_goal}", "unknown type 'pd_goal'; expected one of heading_robot, point_mass_1d, "),
        ("plant: {type: pd_goal}", "('pd_goal' is a term, which does not belong here.)"),
        ("plant: {type: point_mass_1d}\ncontroller: {terms: [{type: heading_attractors}]}",
         "('heading_attractors' is an analysis and a figure, which does not belong here.)"),
        ("plant: {mass: 1}", "missing `type:`"),
        ("plant: {type: point_mass_1d}\nsim: {t_final: fast}", "`sim.t_final`: Input should be a valid number"),
        ("plant: {type: point_mass_1d}\nsimm: {}", "`simm`: unknown field; did you mean `sim`?"),
        # an unknown field names the fields the model has at that place, through lists and component unions
        ("plant: {type: point_mass_1d}\nsim: {tfinal: 3}", "`sim.tfinal`: unknown field; did you mean `t_final`? "
         "(expected one of t_final, dt,"),
        ("plant: {type: point_mass_1d}\ncontroller: {terms: [{type: pd_goal, kpp: 1}]}",
         "`controller.terms[0].kpp`: unknown field; did you mean `kp`? (expected one of name, kp, kd, space)"),
        ("plant: {type: point_mass_1d}\nobstacles: [{shape: {type: circle, radius: 1}, motion: {type: linear, "
         "sped: 1}}]", "`obstacles[0].motion.sped`: unknown field; did you mean `speed`?"),
        ("plant: {type: point_mass_1d}\ninitial: {y: 1}", "unknown states ['y']"),
        ("plant: {type: point_mass_1d}\ncontroller: {terms: [{type: pd_goal, kp: x}]}",
         "`controller.terms[0].kp`"),
        # a plain union of forms is one sentence at the field's own path (not pydantic's `.bool`, `.FirstPoints`)
        ("plant: {type: point_mass_1d}\nsweep: {grid: {plant.mass: [1]}, save_timeseries: some}",
         "field `sweep.save_timeseries`: expected one of its forms: a valid boolean, unable to interpret input | "
         "'all' or 'none' | a valid dictionary"),
        ("plant: {type: point_mass_1d}\nsweep: {grid: {plant.mass: [1]}, save_timeseries: {firts: 1}}",
         "field `sweep.save_timeseries.firts`: unknown field; did you mean `first`?"),
        ("plant: {type: point_mass_1d}\nsim: {t_final: 3}\nsim: {dt: 0.1}",
         "key 'sim' appears twice in one mapping (lines 2 and 3); YAML would keep only the second"),
        ("plant: {type: point_mass_1d}\nsim: {dt: 0.1, dt: 0.2}", "key 'dt' appears twice in one mapping"),
        ("plant: [1, 2", "YAML syntax error at line "),  # libyaml marks the end of the stream
        ("- 1\n- 2", "expected a mapping"),
    ],
)
def test_bad_specs_give_one_paragraph(write_yaml, text, expected):
    path = write_yaml("bad.yaml", text)
    with pytest.raises(SpecError) as info:
        load_spec(path)
    message = str(info.value)
    assert expected in message
    assert str(path) in message and "\n" not in message and "Traceback" not in message


def test_extends_of_a_directory_names_the_file_and_field(write_yaml, tmp_path):
    (tmp_path / "bases").mkdir()
    path = write_yaml("e.yaml", "extends: bases\n")
    with pytest.raises(SpecError) as info:
        load_spec(path)
    expected = f"{path}: field `extends`: expected a regular YAML file, but '{tmp_path / 'bases'}'"
    assert str(info.value).startswith(expected)


def test_missing_file(tmp_path):
    with pytest.raises(SpecError, match="no such file"):
        load_spec(tmp_path / "nope.yaml")


def test_velocity_ppc_violating_eq14_is_rejected(configs):
    with pytest.raises(SpecError) as info:
        load_spec(configs / "vector_potential/ex1_position_velocity.yaml", ["constraints[1].bound=0.2"])
    assert "eq 14" in str(info.value) and "constraints[1]" in str(info.value)


def test_parse_path():
    assert parse_path("a.b[1].c") == ["a", "b", 1, "c"]
    assert parse_path("constraints[0].ppc.width") == ["constraints", 0, "ppc", "width"]


def test_load_raw_records_the_file_chain(write_yaml):
    write_yaml("base.yaml", BASE)
    leaf = write_yaml("leaf.yaml", "extends: base.yaml\n")
    _, files = load_raw(leaf)
    assert [f.rsplit("/", 1)[-1] for f in files] == ["base.yaml", "leaf.yaml"]


def test_initial_names_come_from_the_built_plant(write_yaml):
    """A plant whose states depend on its spec (the tentacle arm's N segments) is checked by its built names."""
    good = write_yaml("arm.yaml", "name: t\nplant: {type: tentacle_arm, segments: 8}\ninitial: {q_8: 0.1}\n")
    assert load_spec(good).initial == {"q_8": 0.1}
    bad = write_yaml("bad.yaml", "name: t\nplant: {type: tentacle_arm, segments: 4}\ninitial: {q_8: 0.1}\n")
    with pytest.raises(SpecError, match="q_8"):
        load_spec(bad)
