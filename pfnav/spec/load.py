"""Read an experiment spec: ``yaml.safe_load``, ``extends:`` chains (deep merge), ``--set`` overrides."""

from __future__ import annotations

import copy
import re
from pathlib import Path
from typing import Any

import yaml

from pfnav.spec.errors import SpecError, format_path

_TOKEN = re.compile(r"([^.\[\]]+)|\[(-?\d+)\]")


def read_yaml(path: Path) -> dict:
    """A YAML mapping from ``path``; syntax errors report line and column."""
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise SpecError(str(path), "no such file") from None
    except OSError as exc:
        raise SpecError(str(path), f"cannot read the file ({exc.strerror})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "unknown position"
        raise SpecError(str(path), f"YAML syntax error at {where}: {exc.problem}") from None
    except yaml.YAMLError as exc:
        raise SpecError(str(path), f"YAML error: {exc}") from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise SpecError(str(path), f"expected a mapping of spec fields at the top level, got {type(data).__name__}")
    return data


def deep_merge(base: dict, override: dict) -> dict:
    """``override`` on top of ``base``: mappings merge recursively, anything else is replaced, and a
    ``null`` deletes the inherited key (like Hydra's ``~key``: ``sweep: {grid: null}`` drops the base's grid)."""
    merged = copy.deepcopy(base)
    for key, value in override.items():
        if value is None:
            merged.pop(key, None)
        elif isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = deep_merge(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


def resolve_extends(path: Path, chain: tuple[Path, ...] = ()) -> tuple[dict, list[str]]:
    """The spec at ``path`` merged over its ``extends:`` base (relative to the file), recursively."""
    path = path.resolve()
    if path in chain:
        cycle = " -> ".join(str(p) for p in (*chain, path))
        raise SpecError(str(chain[0]), f"`extends` cycle: {cycle}")
    data = read_yaml(path)
    base_name = data.pop("extends", None)
    if base_name is None:
        return data, [str(path)]
    if not isinstance(base_name, str):
        raise SpecError(str(path), f"field `extends`: expected a file path, got {base_name!r}")
    base_path = path.parent / base_name
    if not base_path.exists():
        raise SpecError(str(path), f"field `extends`: base file {base_name!r} not found (looked at {base_path})")
    base, files = resolve_extends(base_path, (*chain, path))
    return deep_merge(base, data), [*files, str(path)]


def parse_path(path: str) -> list[str | int]:
    """``a.b[1].c`` -> ``["a", "b", 1, "c"]``."""
    tokens: list[str | int] = []
    position = 0
    for match in _TOKEN.finditer(path):
        if match.start() != position and path[position:match.start()] != ".":
            break
        key, index = match.groups()
        tokens.append(int(index) if index is not None else key)
        position = match.end()
    if not tokens or position != len(path):
        raise ValueError(f"malformed field path {path!r} (expected e.g. sim.t_final or constraints[0].bound)")
    return tokens


def set_path(data: dict, path: str, value: Any) -> None:
    """Set ``value`` at ``path`` in ``data``, creating missing mappings; lists must already hold the index."""
    tokens = parse_path(path)
    node: Any = data
    for depth, token in enumerate(tokens):
        last = depth == len(tokens) - 1
        here = format_path(tokens[: depth + 1])
        if isinstance(token, int):
            if not isinstance(node, list):
                raise ValueError(f"`{format_path(tokens[:depth])}` is not a list, so `{here}` has no index")
            if not -len(node) <= token < len(node):
                raise ValueError(f"`{here}`: index {token} out of range (the list has {len(node)} items)")
        elif not isinstance(node, dict):
            raise ValueError(f"`{format_path(tokens[:depth])}` is a value, not a mapping, so `{here}` does not exist")
        if last:
            node[token] = value
        else:
            if isinstance(node, dict) and token not in node:
                node[token] = [] if isinstance(tokens[depth + 1], int) else {}
            node = node[token]


def get_path(data: Any, path: str) -> Any:
    node = data
    for token in parse_path(path):
        node = node[token]
    return node


def apply_overrides(data: dict, overrides: list[str], source: str) -> dict:
    """Apply ``--set path=value`` overrides (values parsed as YAML)."""
    data = copy.deepcopy(data)
    for item in overrides:
        if "=" not in item:
            raise SpecError(source, f"override {item!r}: expected PATH=VALUE, e.g. sim.t_final=30")
        path, text = item.split("=", 1)
        try:
            value = yaml.safe_load(text) if text.strip() else None
        except yaml.YAMLError:
            value = text
        try:
            set_path(data, path.strip(), value)
        except ValueError as exc:
            raise SpecError(source, f"override {item!r}: {exc}") from None
    return data


def default_name(path: Path) -> str:
    """The path under ``configs/`` without ``.yaml`` (``vector_potential/ex1_free``), else the file stem."""
    parts = path.resolve().with_suffix("").parts
    if "configs" in parts:
        index = len(parts) - 1 - parts[::-1].index("configs")
        if index < len(parts) - 1:
            return "/".join(parts[index + 1 :])
    return path.stem


def load_raw(path: str | Path, overrides: list[str] | None = None) -> tuple[dict, list[str]]:
    """The resolved (extends-merged, overridden) spec mapping and the chain of files it came from."""
    path = Path(path)
    data, files = resolve_extends(path)
    data = apply_overrides(data, overrides or [], str(path))
    data.setdefault("name", default_name(path))
    return data, files


def load_spec(path: str | Path, overrides: list[str] | None = None):
    """Load and validate an experiment spec; raises :class:`SpecError` on any bad input."""
    from pfnav.spec.model import validate_spec

    data, _ = load_raw(path, overrides)
    return validate_spec(data, str(path))
