"""The README's examples are real: every ```yaml block parses, the sweep example validates, the component
example imports what it uses, and the tutorial ("your own scene, your own term") runs as written."""

import os
import re
import subprocess
import sys

import yaml

from pfnav.spec.load import load_spec
from tests.conftest import CONFIGS, ROOT

README = (ROOT / "README.md").read_text()
YAML_BLOCKS = re.findall(r"```yaml\n(.*?)```", README, re.S)
TUTORIAL_FILES = dict(re.findall(r"<!-- file: (\S+) -->\n```\w*\n(.*?)```", README, re.S))
(TUTORIAL_COMMANDS,) = re.findall(r"<!-- tutorial commands -->\n```sh\n(.*?)```", README, re.S)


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

    (snippet,) = [s for s in re.findall(r"```python\n(.*?)```", README, re.S) if "class MyTermSpec" in s]
    tree = ast.parse(snippet)
    imported = {alias.asname or alias.name: node.module for node in tree.body if isinstance(node, ast.ImportFrom)
                for alias in node.names}
    assert {"Literal", "register", "Term", "TermSpec"} <= set(imported)
    for name, module in imported.items():
        assert hasattr(importlib.import_module(module), name), (module, name)


def test_the_tutorial_runs_as_written(tmp_path):
    """Its files are written as the README shows them, its commands run in order (`pfnav` is this
    checkout's CLI), each exits 0, and what the text says it measured holds."""
    assert set(TUTORIAL_FILES) == {"mylab/terms.py", "scene.yaml", "arrival.yaml"}
    for name, text in TUTORIAL_FILES.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    (tmp_path / "mylab" / "__init__.py").write_text("")
    env = {k: v for k, v in os.environ.items() if k not in ("PFNAV_PLUGINS", "PYTEST_CURRENT_TEST")}
    env["PYTHONPATH"] = str(ROOT)
    for line in TUTORIAL_COMMANDS.strip().splitlines():
        words = line.split("#")[0].split()
        if words[0] == "export":
            key, value = words[1].split("=")
            env[key] = os.pathsep.join([value, env[key]]) if key == "PYTHONPATH" else value
            continue
        assert words[0] == "pfnav", line
        done = subprocess.run([sys.executable, "-m", "pfnav.cli", *words[1:]], cwd=tmp_path, env=env,
                              capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, (line, done.stdout[-3000:], done.stderr[-3000:])
    run_dir = tmp_path / "results" / "lab" / "scene"
    assert (run_dir / "figures" / "reached_vs_k.png").exists()
    import csv

    rows = list(csv.DictReader(open(run_dir / "sweep.csv")))
    plain = [float(r["final_goal_error"]) for r in rows if r["controller.terms[2].k"] == "0.0"]
    swirl = [float(r["settling_time"]) for r in rows if r["controller.terms[2].k"] == "3.0"]
    assert [round(e, 1) for e in plain] == [4.4, 4.4] and sorted(round(s, 1) for s in swirl) == [12.9, 15.8]
    assert "mylab" in (run_dir / "manifest.json").read_text()
