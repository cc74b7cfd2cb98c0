"""A spec imports only the components it names (start-up), and the source index that makes this possible
agrees with the registry that importing every component module fills."""

import subprocess
import sys

from pfnav.registry import KINDS, component_index, registered


def test_source_index_lists_every_registered_component():
    indexed = set(component_index())
    loaded = {(kind, name) for kind in KINDS for name in registered(kind)}
    assert indexed == loaded


def test_index_names_the_module_that_registers_it():
    for (kind, name), module in component_index().items():
        assert registered(kind)[name].__module__ == module


def _modules_after_validating(tmp_path, text: str) -> set[str]:
    config = tmp_path / "spec.yaml"
    config.write_text(text)
    code = ("import sys; from pfnav.spec.load import load_spec; from pathlib import Path; "
            f"load_spec(Path({str(config)!r})); print(' '.join(sorted(sys.modules)))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return set(done.stdout.split())


def test_a_spec_imports_only_the_components_it_names(tmp_path):
    from tests.specs import POINT_MASS

    modules = _modules_after_validating(tmp_path, POINT_MASS)
    assert "pfnav.plants.point_mass_1d" in modules
    assert "pfnav.plants.tentacle_arm" not in modules
    assert not any(m.startswith("pfnav.figures.") for m in modules)


def test_an_unknown_type_still_lists_every_registered_name(tmp_path):
    from pfnav.spec.errors import SpecError
    from pfnav.spec.model import validate_spec

    data = {"name": "x", "plant": {"type": "point_mass_1"}}
    try:
        validate_spec(data, "x.yaml")
    except SpecError as error:
        message = str(error)
    else:  # pragma: no cover - the assert below says what went wrong
        message = ""
    assert "Did you mean 'point_mass_1d'?" in message
    assert "unicycle" in message  # the full list, not only the spec's own components
