"""Read an experiment spec: ``yaml.safe_load``, ``extends:`` chains (deep merge), ``--set`` overrides."""

from __future__ import annotations

import copy
import re
import stat
from pathlib import Path
from typing import Any

import yaml

from pfnav.spec.errors import SpecError, describe, format_path

_TOKEN = re.compile(r"([^.\[\]]+)|\[(-?\d+)\]")


# Input limits (documented in the README, "Input limits"): a spec is small text, so anything far larger is
# hostile or a mistake, and must fail fast instead of exhausting memory or time.
MAX_CONFIG_BYTES = 2 * 1024 * 1024  # a spec file and all its `extends:` bases together
MAX_YAML_NODES = 500_000  # YAML nodes after expanding aliases (an alias bomb expands exponentially)
MAX_YAML_CHARS = 4 * MAX_CONFIG_BYTES  # characters of scalar values after expanding aliases
MAX_YAML_DEPTH = 100  # nesting of mappings/lists
MAX_EXTENDS_DEPTH = 32  # files in one `extends:` chain


def read_text_capped(path: Path, budget: int = MAX_CONFIG_BYTES) -> str:
    """The UTF-8 text of the regular file ``path``, refusing files over ``budget`` bytes (never reads more)."""
    try:
        info = path.stat()
    except FileNotFoundError:
        raise SpecError(str(path), "no such file") from None
    except OSError as exc:
        raise SpecError(str(path), f"cannot read the file ({exc.strerror})") from None
    if not stat.S_ISREG(info.st_mode):
        kinds = {stat.S_ISDIR: "a directory", stat.S_ISCHR: "a character device", stat.S_ISBLK: "a block device",
                 stat.S_ISFIFO: "a pipe", stat.S_ISSOCK: "a socket"}
        kind = next((name for test, name in kinds.items() if test(info.st_mode)), "not a regular file")
        raise SpecError(str(path), f"expected a regular YAML file, found {kind}")
    if info.st_size > budget:
        raise SpecError(str(path), f"the file has {info.st_size:,} bytes; a spec (with its `extends:` bases) may "
                                   f"have at most {MAX_CONFIG_BYTES:,} bytes")
    try:
        with open(path, "rb") as handle:
            raw = handle.read(budget + 1)  # the size can change after stat: never read past the budget
    except OSError as exc:
        raise SpecError(str(path), f"cannot read the file ({exc.strerror})") from None
    if len(raw) > budget:
        raise SpecError(str(path), f"the file is larger than the limit of {MAX_CONFIG_BYTES:,} bytes")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise SpecError(str(path), f"not UTF-8 text: undecodable byte 0x{raw[exc.start]:02x} at byte {exc.start} "
                                   f"(line {line}); a spec must be a UTF-8 YAML file") from None


def _check_node_graph(root: yaml.Node) -> None:
    """Refuse recursive aliases, deep nesting and documents whose alias expansion exceeds MAX_YAML_NODES
    nodes or MAX_YAML_CHARS characters.

    The composed graph shares aliased nodes, so its expanded size is counted with memoisation in time linear
    in the distinct nodes, before anything expands it (construction, validation, error messages)."""
    size: dict[int, int] = {}
    chars: dict[int, int] = {}  # characters of the scalars once expanded (one long string aliased many times)
    on_path: set[int] = set()
    stack: list[tuple[yaml.Node, int, bool]] = [(root, 1, False)]
    while stack:
        node, depth, children_done = stack.pop()
        key = id(node)
        if children_done:
            on_path.discard(key)
            children = _children(node)
            size[key] = 1 + sum(size[id(c)] for c in children)
            chars[key] = len(node.value) if isinstance(node, yaml.ScalarNode) else sum(chars[id(c)] for c in children)
            if size[key] > MAX_YAML_NODES:
                raise ValueError(f"the document expands to more than {MAX_YAML_NODES:,} YAML nodes (an alias "
                                 "bomb, or a spec far larger than any experiment needs)")
            if chars[key] > MAX_YAML_CHARS:
                raise ValueError(f"the document's aliases expand to more than {MAX_YAML_CHARS:,} characters of "
                                 "values (an alias bomb)")
            continue
        if key in size:
            continue
        if key in on_path:
            raise ValueError("a YAML alias refers to a node that contains it (a recursive structure)")
        if depth > MAX_YAML_DEPTH:
            raise ValueError(f"mappings/lists nested more than {MAX_YAML_DEPTH} levels deep")
        if isinstance(node, yaml.MappingNode):
            _refuse_duplicate_keys(node)
        on_path.add(key)
        stack.append((node, depth, True))
        stack.extend((child, depth + 1, False) for child in _children(node) if id(child) not in size)


def _refuse_duplicate_keys(node: yaml.MappingNode) -> None:
    """A key given twice in one mapping (two `sim:` sections, say): YAML would keep the last one silently."""
    seen: dict[str, yaml.Node] = {}
    for key_node, _ in node.value:
        if not isinstance(key_node, yaml.ScalarNode) or key_node.tag == "tag:yaml.org,2002:merge":
            continue
        if key_node.value in seen:
            first, again = seen[key_node.value].start_mark.line + 1, key_node.start_mark.line + 1
            raise ValueError(f"key {key_node.value[:100]!r} appears twice in one mapping (lines {first} and "
                             f"{again}); YAML would keep only the second: merge them into one")
        seen[key_node.value] = key_node


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.MappingNode):
        return [part for pair in node.value for part in pair]
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    return []


_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def parse_yaml(text: str) -> Any:
    """``yaml.safe_load`` with the node limits of :func:`_check_node_graph` checked before construction."""
    loader = _Loader(text)
    try:
        try:
            node = loader.get_single_node()
        except RecursionError:
            raise ValueError(f"mappings/lists nested more than {MAX_YAML_DEPTH} levels deep") from None
        if node is None:
            return None
        _check_node_graph(node)
        return loader.construct_document(node)
    finally:
        loader.dispose()


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def read_yaml(path: Path, budget: int = MAX_CONFIG_BYTES) -> tuple[dict, int]:
    """A YAML mapping from ``path`` and its size in bytes; syntax errors report line and column."""
    text = read_text_capped(path, budget)
    try:
        data = parse_yaml(text)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "unknown position"
        raise SpecError(str(path), f"YAML syntax error at {where}: {_one_line(exc.problem)}") from None
    except yaml.YAMLError as exc:
        raise SpecError(str(path), f"YAML error: {_one_line(exc)}") from None
    except ValueError as exc:
        raise SpecError(str(path), str(exc)) from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise SpecError(str(path), f"expected a mapping of spec fields at the top level, got {type(data).__name__}")
    return data, len(text.encode("utf-8"))


def deep_merge(base: dict, override: dict, inherited: bool = False, _at: tuple = ()) -> dict:
    """``override`` on top of ``base``: mappings merge recursively, anything else is replaced, and a
    ``null`` deletes the inherited key (like Hydra's ``~key``: ``sweep: {grid: null}`` drops the base's grid).
    With ``inherited`` (``override`` extends ``base``), a ``null`` for a key the base does not have is a
    ValueError naming it: a misspelt deletion would otherwise keep what it meant to delete."""
    merged = copy.deepcopy(base)
    for key, value in override.items():
        if value is None:
            if inherited and key not in merged:
                raise ValueError(format_path((*_at, key)))
            merged.pop(key, None)
        elif isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = deep_merge(merged[key], value, inherited, (*_at, key))
        else:
            merged[key] = copy.deepcopy(value)
    return merged


def resolve_extends(path: Path) -> tuple[dict, list[str]]:
    """The spec at ``path`` merged over its ``extends:`` bases (each relative to its file), at most
    MAX_EXTENDS_DEPTH files and MAX_CONFIG_BYTES bytes in all."""
    chain: list[Path] = []
    layers: list[dict] = []
    budget = MAX_CONFIG_BYTES
    current = Path(path)
    while True:
        resolved = current.resolve()
        if resolved in chain:
            cycle = " -> ".join(str(p) for p in (*chain, resolved))
            raise SpecError(str(chain[0]), f"`extends` cycle: {cycle}")
        if len(chain) >= MAX_EXTENDS_DEPTH:
            raise SpecError(str(chain[0]), f"field `extends`: the chain of bases is more than {MAX_EXTENDS_DEPTH} "
                                           f"files long (stopped at {chain[-1]})")
        data, size = read_yaml(current if not chain else resolved, budget)  # the top file as named
        budget -= size
        chain.append(resolved)
        base_name = data.pop("extends", None)
        layers.append(data)
        if base_name is None:
            break
        if not isinstance(base_name, str) or not base_name.strip():
            raise SpecError(str(resolved), f"field `extends`: expected a file path, got {describe(base_name)}")
        current = resolved.parent / base_name
        try:
            found = current.exists()
        except OSError as exc:  # e.g. a name too long for the file system
            raise SpecError(str(resolved), f"field `extends`: cannot use the base file {describe(base_name)} "
                                           f"({exc.strerror})") from None
        if not found:
            raise SpecError(str(resolved), f"field `extends`: base file {describe(base_name)} not found (looked at "
                                           f"{str(current)[:400]!r})")
        if not current.is_file():
            raise SpecError(str(resolved), f"field `extends`: expected a regular YAML file, but "
                                           f"{str(current)[:400]!r} is a directory or special file")
    merged: dict = {}
    for depth, (data, file) in enumerate(zip(reversed(layers), reversed(chain), strict=True)):
        try:
            merged = deep_merge(merged, data, inherited=depth > 0)
        except ValueError as exc:
            bases = ", ".join(p.name for p in reversed(chain[len(chain) - depth:]))
            raise SpecError(str(file if depth < len(chain) - 1 else path), f"field `{exc}`: `null` deletes an "
                            f"inherited key, but the bases ({bases}) have no `{exc}`") from None
    return merged, [str(p) for p in reversed(chain)]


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
        raise ValueError(f"malformed field path {describe(path)} (expected e.g. sim.t_final or constraints[0].bound)")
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
                size = f"has {len(node)} item{'s' if len(node) != 1 else ''}" if node else "is empty"
                raise ValueError(f"`{here}`: index {token} out of range (the list {size})")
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
            raise SpecError(source, f"override {describe(item)}: expected PATH=VALUE, e.g. sim.t_final=30")
        path, text = item.split("=", 1)
        if len(text) > MAX_CONFIG_BYTES:
            raise SpecError(source, f"override of `{path.strip()}`: the value has more than {MAX_CONFIG_BYTES:,} bytes")
        try:
            value = parse_yaml(text) if text.strip() else None
        except yaml.YAMLError as exc:
            if text.lstrip()[:1] in ("[", "{"):  # meant as a list or mapping: a plain string would mislead later
                problem = getattr(exc, "problem", None) or _one_line(str(exc))
                hint = ('; inside {...} quote keys holding [ ] , such as "constraints[0].ppc.width"'
                        if text.lstrip().startswith("{") else "")
                raise SpecError(source, f"override of `{path.strip()}`: the value {describe(text)} is not valid "
                                f"YAML ({problem}){hint}") from None
            value = text  # e.g. name=a:b stays the string it reads as
        except ValueError as exc:
            raise SpecError(source, f"override of `{path.strip()}`: {exc}") from None
        try:
            set_path(data, path.strip(), value)
        except ValueError as exc:
            raise SpecError(source, f"override {describe(item)}: {exc}") from None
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
