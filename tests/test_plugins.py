"""Plugins: a researcher's own components in their own package, enabled by installing it (an entry point in
the ``pfnav.components`` group) or by naming it (``--plugins``); a spec requiring one never imports it."""

import json
import os
import subprocess
import sys
import textwrap

from tests.conftest import ROOT

TERM = '''
"""A lab's own term (a plugin): viscous drag on the task velocity."""
from typing import Literal

from pfnav.control.base import Term, TermSpec
from pfnav.registry import register


@register("term", "lab_drag")
class LabDragSpec(TermSpec):
    """Viscous drag -c v on the task velocity (a lab's plugin term)."""
    type: Literal["lab_drag"] = "lab_drag"
    c: float = 0.5
    batch_fields = ("c",)

    def build(self, batch=None, world=None):
        return LabDrag(self.label, self.stacked(batch, "c"), world)


class LabDrag(Term):
    def __init__(self, name, c, world):
        self.name, self.c, self.plant = name, c[:, None], world.plant

    def __call__(self, t, state):
        return self.plant.to_generalized(state, -self.c * self.plant.task_velocity(state))
'''

SPEC = """name: lab/drag
plugins: [{plugin}]
plant: {{type: point_mass_1d}}
controller:
  goal: [0.0]
  terms:
    - {{type: pd_goal, name: goal, kp: 1.0, kd: 0.0}}
    - {{type: lab_drag, name: drag, c: 0.6}}
initial: {{x: 1.0}}
sim: {{t_final: 20.0, dt: 0.01}}
expect:
  - {{kind: check, metric: final_state.x, op: approx, value: 0.0, abs: 0.01,
     claim: "the drag term damps the PD to the goal", note: "without drag the PD (kd = 0) never settles"}}
"""


def _lab_package(root, git: bool = True):
    """``root/mylab`` (a package with one term module), optionally a git repository with a dirty file."""
    package = root / "mylab"
    package.mkdir(parents=True)
    (package / "__init__.py").write_text('"""A lab\'s pfnav components."""\n')
    (package / "terms.py").write_text(textwrap.dedent(TERM))
    if git:
        env = {**os.environ, "GIT_AUTHOR_NAME": "t", "GIT_AUTHOR_EMAIL": "t@t", "GIT_COMMITTER_NAME": "t",
               "GIT_COMMITTER_EMAIL": "t@t"}
        for command in (["init", "-q"], ["add", "."], ["commit", "-qm", "lab"]):
            subprocess.run(["git", "-C", str(root), *command], check=True, env=env, capture_output=True)
    return package


def _install_by_entry_point(site, version="0.3.1"):
    """What `pip install` leaves behind: a dist-info folder whose entry_points.txt declares the plugin."""
    info = site / f"mylab-{version}.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: mylab\nVersion: {version}\n")
    (info / "entry_points.txt").write_text("[pfnav.components]\nmylab = mylab\n")
    (info / "top_level.txt").write_text("mylab\n")


def _pfnav(args, cwd, pythonpath=(), env_plugins=None):
    env = {k: v for k, v in os.environ.items() if k not in ("PFNAV_PLUGINS", "PYTEST_CURRENT_TEST")}
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), *map(str, pythonpath)])
    if env_plugins:
        env["PFNAV_PLUGINS"] = env_plugins
    return subprocess.run([sys.executable, "-m", "pfnav.cli", *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=300)


def test_a_plugin_named_on_the_command_line_runs_and_is_recorded(tmp_path):
    lab = tmp_path / "lab"
    package = _lab_package(lab)
    (package / "terms.py").write_text((package / "terms.py").read_text() + "\n# an uncommitted edit\n")
    spec = tmp_path / "drag.yaml"
    spec.write_text(SPEC.format(plugin="mylab"))
    done = _pfnav(["--plugins", "mylab", "run", str(spec), "--out", str(tmp_path / "out")], cwd=tmp_path,
                  pythonpath=[lab])
    assert done.returncode == 0, done.stderr
    manifest = json.loads((tmp_path / "out" / "lab" / "drag" / "manifest.json").read_text())
    (plugin,) = manifest["plugins"]
    assert plugin["name"] == "mylab" and plugin["origin"] == "--plugins"
    lab_head = subprocess.run(["git", "-C", str(lab), "rev-parse", "HEAD"], capture_output=True, text=True)
    assert plugin["commit"] == lab_head.stdout.strip()
    assert plugin["dirty"] is True and len(plugin["source_sha256"]) == 64
    pfnav_head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True)
    # pfnav's own repository, not the working directory's (tmp_path is in none)
    assert manifest["pfnav"]["commit"] == manifest["git_commit"] == pfnav_head.stdout.strip()
    assert manifest["pfnav"]["version"] == manifest["pfnav_version"]
    claims = json.loads((tmp_path / "out" / "lab" / "drag" / "claims.json").read_text())
    assert claims[0]["passed"], claims


def test_a_spec_requiring_a_plugin_never_imports_it(tmp_path):
    lab = tmp_path / "lab"
    package = _lab_package(lab, git=False)
    (package / "__init__.py").write_text("open(__file__ + '.imported', 'w').close()\n")
    spec = tmp_path / "drag.yaml"
    spec.write_text(SPEC.format(plugin="mylab"))
    done = _pfnav(["run", str(spec), "--out", str(tmp_path / "out")], cwd=tmp_path, pythonpath=[lab])
    assert done.returncode == 2
    message = " ".join(done.stderr.split())
    assert "requires plugin 'mylab', which is not enabled" in message
    assert "--plugins mylab" in message and "PFNAV_PLUGINS=mylab" in message
    assert not (package / "__init__.py.imported").exists()  # importable, yet not imported
    assert not (tmp_path / "out" / "lab").exists()


def test_an_installed_entry_point_enables_the_plugin_for_list_schema_and_run(tmp_path):
    site = tmp_path / "site"
    _lab_package(site, git=False)
    _install_by_entry_point(site)
    listed = _pfnav(["list"], cwd=tmp_path, pythonpath=[site])
    assert listed.returncode == 0, listed.stderr
    (line,) = [line for line in listed.stdout.splitlines() if "lab_drag" in line]
    assert "[mylab]" in line and "Viscous drag" in line
    schema = json.loads(_pfnav(["schema"], cwd=tmp_path, pythonpath=[site]).stdout)
    assert schema["$defs"]["LabDragSpec"]["x-pfnav-package"] == "mylab"
    assert schema["$defs"]["PDGoalSpec"]["x-pfnav-package"] == "pfnav"
    spec = tmp_path / "drag.yaml"
    spec.write_text(SPEC.format(plugin="mylab"))
    done = _pfnav(["run", str(spec), "--out", str(tmp_path / "out")], cwd=tmp_path, pythonpath=[site])
    assert done.returncode == 0, done.stderr
    (plugin,) = json.loads((tmp_path / "out" / "lab" / "drag" / "manifest.json").read_text())["plugins"]
    assert (plugin["origin"], plugin["distribution"], plugin["version"]) == ("entry point", "mylab", "0.3.1")
    assert plugin["commit"] is None and plugin["dirty"] is None  # not in a repository


def test_a_plugin_given_as_a_file_path_through_the_environment(tmp_path):
    module = tmp_path / "lab_terms.py"
    module.write_text(textwrap.dedent(TERM))
    spec = tmp_path / "drag.yaml"
    spec.write_text(SPEC.format(plugin="lab_terms"))
    done = _pfnav(["validate", str(spec)], cwd=tmp_path, env_plugins=str(module))
    assert done.returncode == 0, done.stderr
    broken = _pfnav(["validate", str(spec)], cwd=tmp_path, env_plugins="no_such_lab_module")
    assert broken.returncode == 2
    assert "cannot import plugin 'no_such_lab_module'" in " ".join(broken.stderr.split())


def test_a_broken_installed_plugin_is_bad_input_naming_it(tmp_path):
    site = tmp_path / "site"
    package = _lab_package(site, git=False)
    (package / "terms.py").write_text("raise RuntimeError('half-written module')\n")
    _install_by_entry_point(site)
    done = _pfnav(["list"], cwd=tmp_path, pythonpath=[site])
    assert done.returncode == 2
    message = " ".join(done.stderr.split())
    assert "plugin 'mylab' failed to import: RuntimeError: half-written module" in message
    assert "Traceback" not in done.stderr


def test_a_process_started_later_gets_the_plugins_given_on_the_command_line(tmp_path):
    """--plugins exports PFNAV_PLUGINS, so worker processes that do not fork from the CLI (dask, spawn)
    enable the same plugins when their registry first loads."""
    module = tmp_path / "lab_terms.py"
    module.write_text(textwrap.dedent(TERM))
    code = ("import os, subprocess, sys; from pfnav import plugins; plugins.enable([sys.argv[1]]); "
            "child = 'from pfnav.registry import registered; print(\"lab_drag\" in registered(\"term\"))'; "
            "print(os.environ['PFNAV_PLUGINS']); sys.stdout.flush(); subprocess.run([sys.executable, '-c', child])")
    env = {k: v for k, v in os.environ.items() if k != "PFNAV_PLUGINS"}
    env["PYTHONPATH"] = str(ROOT)
    done = subprocess.run([sys.executable, "-c", code, str(module)], env=env, capture_output=True, text=True,
                          cwd=tmp_path, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == [str(module), "True"]
