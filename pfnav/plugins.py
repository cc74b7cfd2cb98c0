"""Components from outside the pfnav package: plugins.

A plugin is a module (or a package, whose submodules are imported too) that registers components with
``@register(kind, name)``, exactly like pfnav's own. pfnav finds it in two ways, both the user's decision:

- an installed distribution declares it in the entry-point group ``pfnav.components``
  (``[project.entry-points."pfnav.components"] mylab = "mylab.pfnav_components"``): installing it enables it;
- the user names it: ``pfnav --plugins mylab.terms ...`` or ``PFNAV_PLUGINS=mylab.terms`` (comma-separated;
  a module name on ``sys.path``, or a path to a ``.py`` file or a package directory).

A spec may *require* a plugin by name (``plugins: [mylab]``), but it never makes pfnav import anything: a
required plugin that is not enabled is bad input (exit 2) saying how to enable it, so a spec someone shared
runs no code of theirs. A plugin's name is its entry point's name, or the module name given.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import importlib
import importlib.util
import os
import pkgutil
import subprocess
import sys
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

from pfnav.spec.errors import SpecError

GROUP = "pfnav.components"
ENV = "PFNAV_PLUGINS"


@dataclass(frozen=True)
class Plugin:
    """An enabled plugin: its name, its module, where it came from and its distribution (if installed)."""

    name: str
    module: str
    origin: str  # "entry point", "--plugins" or "PFNAV_PLUGINS"
    distribution: str | None = None
    path: str | None = None  # a .py file or package directory given by path (put on sys.path's front)


_NAMED: dict[str, Plugin] = {}  # enabled by the user (--plugins, PFNAV_PLUGINS), in order


class PluginError(SpecError):
    """A plugin that cannot be enabled (not importable, a broken module): bad input, exit 2."""


@functools.cache
def entry_point_plugins() -> tuple[Plugin, ...]:
    """The plugins that installed distributions declare in the ``pfnav.components`` group."""
    found = []
    for point in metadata.entry_points(group=GROUP):
        dist = point.dist.metadata["Name"] if point.dist is not None else None
        found.append(Plugin(point.name, point.module, "entry point", dist))
    return tuple(sorted(found, key=lambda p: p.name))


_ENV_READ = False


def enabled() -> list[Plugin]:
    """Every enabled plugin: the installed entry points, then the ones the user named (PFNAV_PLUGINS, read
    once per process, then ``--plugins``)."""
    global _ENV_READ
    if not _ENV_READ:
        _ENV_READ = True
        enable(names_from_env(), ENV)
    return [*entry_point_plugins(), *_NAMED.values()]


def command_line_plugins() -> list[str]:
    """The plugins given with ``--plugins`` (a resume hint repeats them; PFNAV_PLUGINS stays in the shell)."""
    return [p.path or p.module for p in _NAMED.values() if p.origin == "--plugins"]


def names_from_env() -> list[str]:
    return split_names(os.environ.get(ENV, ""))


def split_names(text: str | list[str]) -> list[str]:
    items = [text] if isinstance(text, str) else text
    return [name.strip() for item in items for name in item.split(",") if name.strip()]


def enable(names: list[str], origin: str = "--plugins") -> list[Plugin]:
    """Enable and import the named plugin modules (the user's explicit choice); a name that cannot be
    imported is a :class:`PluginError` naming it and why."""
    plugins = []
    for name in names:
        plugin = _plugin_for(name, origin)
        _NAMED.setdefault(plugin.name, plugin)
        try:
            import_plugin(plugin)
        except PluginError:
            _NAMED.pop(plugin.name, None)
            raise
        plugins.append(plugin)
    if origin == "--plugins" and plugins:  # worker processes started later (dask, spawn) enable them too
        os.environ[ENV] = ",".join(dict.fromkeys([*names_from_env(), *(p.path or p.module for p in plugins)]))
    from pfnav import registry

    registry.plugins_changed()
    return plugins


def _plugin_for(name: str, origin: str) -> Plugin:
    path = Path(name)
    if name.endswith(".py") or os.sep in name or path.is_dir():
        if not path.exists():
            raise PluginError(origin, f"no such plugin file or package directory {name!r}")
        path = path.resolve()
        module = path.stem if path.suffix == ".py" else path.name
        folder = str(path.parent)
        if folder not in sys.path:
            sys.path.insert(0, folder)
        return Plugin(module, module, origin, _distribution_of(module), str(path))
    return Plugin(name, name, origin, _distribution_of(name))


def _distribution_of(module: str) -> str | None:
    with contextlib.suppress(Exception):
        names = metadata.packages_distributions().get(module.split(".")[0])
        if names:
            return names[0]
    return None


def plugin_modules(plugin: Plugin) -> list[str]:
    """The module of ``plugin`` and, for a package, its submodules (found without importing them)."""
    spec = importlib.util.find_spec(plugin.module)
    if spec is None:
        return []
    modules = [plugin.module]
    if spec.submodule_search_locations:
        modules += [f"{plugin.module}.{info.name}" for info in pkgutil.iter_modules(spec.submodule_search_locations)]
    return modules


def import_plugin(plugin: Plugin) -> None:
    """Import ``plugin``'s module (and its submodules): its ``@register`` calls fill the registry."""
    try:
        if importlib.util.find_spec(plugin.module) is None:
            raise ModuleNotFoundError(plugin.module)
        for module in plugin_modules(plugin):
            importlib.import_module(module)
    except ModuleNotFoundError as exc:
        raise PluginError(plugin.origin, f"cannot import plugin {plugin.name!r} (no module {exc.name!r} on "
                          f"the Python path; install its package, add its folder to PYTHONPATH, or give the path "
                          f"of its .py file or package directory)") from None
    except Exception as exc:  # the plugin's own code failed: say so, without a traceback
        raise PluginError(plugin.origin, f"plugin {plugin.name!r} failed to import: "
                          f"{type(exc).__name__}: {exc}") from None


def missing(required: list[str]) -> list[str]:
    """The required plugin names that are not enabled (by name or by module)."""
    known = {p.name for p in enabled()} | {p.module for p in enabled()}
    return [name for name in required if name not in known]


def how_to_enable(name: str) -> str:
    return (f"enable it yourself if you trust its code: install the package that declares it in the entry-point "
            f"group `{GROUP}`, or pass `pfnav --plugins {name} ...`, or set {ENV}={name} (a spec never imports "
            f"code on its own)")


def package_of(module: str) -> str:
    """Who provides a component of ``module``: ``pfnav``, or the plugin (and its distribution)."""
    if module == "pfnav" or module.startswith("pfnav."):
        return "pfnav"
    for plugin in enabled():
        if module == plugin.module or module.startswith(plugin.module + "."):
            return f"{plugin.name} ({plugin.distribution})" if plugin.distribution not in (None, plugin.name) \
                else plugin.name
    return module.split(".")[0]


# --- provenance: versions, commits and dirty flags from each package's own repository ---------------------

def source_state(folder: str | Path, files: list[Path] | None = None) -> dict:
    """``{commit, dirty}`` of the git repository holding ``folder`` (None, None outside a repository),
    ``dirty`` meaning uncommitted changes (new files too) under ``folder``; and ``source_sha256``, a
    hash of the ``.py`` sources, which records an uncommitted component's exact code even without git."""
    folder = Path(folder)
    commit = dirty = None
    try:
        head = subprocess.run(["git", "-C", str(folder), "rev-parse", "HEAD"], capture_output=True, text=True,
                              timeout=5, check=False)
        if head.returncode == 0 and head.stdout.strip():
            commit = head.stdout.strip()
            scope = [str(f) for f in files] if files else ["."]
            status = subprocess.run(["git", "-C", str(folder), "status", "--porcelain", "--", *scope],
                                    capture_output=True, text=True, timeout=10, check=False)
            dirty = bool(status.stdout.strip()) if status.returncode == 0 else None
    except (OSError, subprocess.SubprocessError):
        pass
    digest = hashlib.sha256()
    sources = files if files is not None else sorted(folder.rglob("*.py"))
    for path in sources:
        with contextlib.suppress(OSError):
            digest.update(str(path.relative_to(folder) if path.is_relative_to(folder) else path.name).encode())
            digest.update(path.read_bytes())
    return {"commit": commit, "dirty": dirty, "source_sha256": digest.hexdigest()}


@functools.cache
def pfnav_state() -> dict:
    """pfnav's version and the commit / dirty flag of the repository pfnav itself is in (not the cwd's)."""
    from pfnav import __version__

    return {"version": __version__, **source_state(Path(__file__).resolve().parent)}


def plugin_state(plugin: Plugin) -> dict:
    """A plugin's provenance for manifest.json: name, module, origin, distribution version, repository."""
    version = None
    if plugin.distribution:
        with contextlib.suppress(metadata.PackageNotFoundError):
            version = metadata.version(plugin.distribution)
    record = {"name": plugin.name, "module": plugin.module, "origin": plugin.origin,
              "distribution": plugin.distribution, "version": version, "path": None,
              "commit": None, "dirty": None, "source_sha256": None}
    spec = importlib.util.find_spec(plugin.module)
    if spec is not None and spec.origin and spec.origin.endswith(".py"):
        origin = Path(spec.origin).resolve()
        is_package = bool(spec.submodule_search_locations)
        folder = origin.parent
        record["path"] = str(folder if is_package else origin)
        record.update(source_state(folder, None if is_package else [origin]))
    return record


def imported_plugins() -> list[Plugin]:
    """The enabled plugins whose module this process has imported (those that can affect a run)."""
    return [p for p in enabled() if p.module in sys.modules]
