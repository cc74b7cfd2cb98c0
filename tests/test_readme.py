"""The README's examples are real: every ```yaml block parses, and the sweep example validates."""

import re

import yaml

from pfnav.spec.load import load_spec
from tests.conftest import CONFIGS, ROOT

YAML_BLOCKS = re.findall(r"```yaml\n(.*?)```", (ROOT / "README.md").read_text(), re.S)


def test_every_yaml_block_parses():
    assert len(YAML_BLOCKS) >= 2
    for block in YAML_BLOCKS:
        assert isinstance(yaml.safe_load(block), dict), block[:60]


def test_sweep_example_validates_on_an_example_1_spec(write_yaml):
    (sweep_block,) = [block for block in YAML_BLOCKS if block.startswith("sweep:")]
    base = CONFIGS / "vector_potential" / "ex1_position_dx.yaml"
    spec = load_spec(write_yaml("readme_sweep.yaml", f"extends: {base}\nfigures: null\n" + sweep_block))
    assert set(spec.sweep.grid) == {"constraints[0].ppc.width"}
    assert set(spec.sweep.random.parameters) == {"controller.goal[0]"}


def test_the_component_example_is_complete_python():
    """The "Adding a component" snippet compiles and imports what it uses (checked against the package)."""
    import ast
    import importlib

    (snippet,) = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S)
    tree = ast.parse(snippet)
    imported = {alias.asname or alias.name: node.module for node in tree.body if isinstance(node, ast.ImportFrom)
                for alias in node.names}
    assert {"Literal", "register", "Term", "TermSpec"} <= set(imported)
    for name, module in imported.items():
        assert hasattr(importlib.import_module(module), name), (module, name)
