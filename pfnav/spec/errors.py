"""One-paragraph, traceback-free errors for bad input: file, field path, what was expected, what was found."""

from __future__ import annotations

import difflib
import reprlib
import types
import typing
from collections.abc import Sequence
from typing import Any

from pydantic import BaseModel


class SpecError(Exception):
    """Bad input (spec file, override, path). The CLI prints it as one paragraph and exits 2."""

    def __init__(self, source: str, message: str):
        self.source = source
        self.message = message
        super().__init__(f"{source}: {message}")


def format_path(loc: Sequence[Any]) -> str:
    """``("a", "b", 1, "c")`` -> ``a.b[1].c``."""
    text = ""
    for part in loc:
        if isinstance(part, int):
            text += f"[{part}]"
        else:
            text += ("." if text else "") + str(part)
    return text or "(top level)"


def clean_loc(loc: Sequence[Any], data: Any) -> list[Any]:
    """Drop the discriminator tags pydantic inserts into error locations (``plant.point_mass_1d.mass``)."""
    cleaned: list[Any] = []
    node = data
    for part in loc:
        if isinstance(node, dict):
            if part in node:
                node = node[part]
                cleaned.append(part)
            elif node.get("type") == part:
                continue
            else:
                node = None
                cleaned.append(part)
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            node = node[part]
            cleaned.append(part)
        else:
            node = None
            cleaned.append(part)
    return cleaned


MAX_REPORTED_ERRORS = 8  # one paragraph: the first few field errors, then a count

_SHORT = reprlib.Repr()
_SHORT.maxlevel, _SHORT.maxstring, _SHORT.maxother = 3, 60, 60
_SHORT.maxlist = _SHORT.maxtuple = _SHORT.maxdict = _SHORT.maxset = 4


def describe(value: Any) -> str:
    """A short repr of ``value`` that never walks a huge (aliased, recursive) structure: reprlib looks at a
    few items of a few levels only, so an error message costs the same whatever the input holds."""
    text = _SHORT.repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _members(annotation: Any) -> list[Any]:
    """The types an annotation can hold: through ``Annotated``, ``X | None`` and unions."""
    if typing.get_origin(annotation) is typing.Annotated:
        return _members(typing.get_args(annotation)[0])
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        return [m for arg in typing.get_args(annotation) if arg is not type(None) for m in _members(arg)]
    return [annotation]


def _step(annotation: Any, part: Any) -> Any:
    """The annotation one element of a pydantic error location further in (a field, an item, a union's tag)."""
    members = _members(annotation)
    for member in members:  # a union tag: the component's `type:` name, or the class name pydantic uses
        if isinstance(member, type) and issubclass(member, BaseModel) and len(members) > 1:
            field = member.model_fields.get("type")
            if part == member.__name__ or (field is not None and field.default == part):
                return member
    for member in members:
        if isinstance(member, type) and issubclass(member, BaseModel) and part in member.model_fields:
            return member.model_fields[part].annotation
        args = typing.get_args(member)
        if isinstance(part, int) and typing.get_origin(member) in (list, tuple, Sequence) and args:
            return args[0]
        if typing.get_origin(member) is dict and len(args) == 2:
            return args[1]
    return None


def known_fields(model: type[BaseModel] | None, loc: Sequence[Any]) -> list[str]:
    """The field names of the spec model at a raw pydantic error location (empty when it cannot be told)."""
    annotation: Any = model
    for part in loc:
        annotation = _step(annotation, part) if annotation is not None else None
    models = [m for m in _members(annotation) if isinstance(m, type) and issubclass(m, BaseModel)]
    if len(models) != 1:
        return []
    fields = [name for name in models[0].model_fields if name not in ("type", "ablate")]
    # `ablate` last, and only where the component declares ablations (every spec has the field)
    return fields + ["ablate"] if getattr(models[0], "ablations", None) else fields


def _unknown_field(path: str, field: Any, fields: list[str]) -> str:
    if not fields:
        return f"field `{path}`: unknown field (not part of the spec here)"
    close = difflib.get_close_matches(str(field), fields, n=1)
    hint = f"; did you mean `{close[0]}`?" if close else ""
    return f"field `{path}`: unknown field{hint} (expected one of {', '.join(fields)})"


_PRIMITIVE_FORMS = ("bool", "int", "float", "str", "list", "dict")


def strip_branches(model: type[BaseModel] | None, loc: Sequence[Any]) -> tuple[list[Any], bool]:
    """An error location without the branch names of plain (not ``type:``-tagged) unions, and whether it had
    any. For ``save_timeseries: all | none | bool | {first: K}`` pydantic reports one error per form under
    names like ``bool``, ``literal['all','none']`` or ``FirstPoints``, which are not part of the spec's path."""
    annotation: Any = model
    kept: list[Any] = []
    branched = False
    for part in loc:
        members = _members(annotation) if annotation is not None else []
        if len(members) > 1 and isinstance(part, str):
            fields = any(isinstance(m, type) and issubclass(m, BaseModel) and part in m.model_fields for m in members)
            named = [m for m in members if getattr(m, "__name__", None) == part]
            if not fields and (named or "[" in part or part in _PRIMITIVE_FORMS):
                branched = True
                annotation = named[0] if named else None
                continue
        kept.append(part)
        annotation = _step(annotation, part) if annotation is not None else None
    return kept, branched


def _union_forms(items: list[dict], model, data) -> list[dict]:
    """Errors of the forms of a plain union at one field merged into one (the field's path, each form's
    message), so that the path a user sees is the field's, not pydantic's branch names."""
    merged: list[dict] = []
    by_path: dict[str, dict] = {}
    for item in items:
        loc, branched = strip_branches(model, item["loc"]) if model is not None else (item["loc"], False)
        if not branched:
            merged.append(item)
        elif item["type"] in ("missing", "extra_forbidden"):  # inside a form that is a mapping: its own field
            merged.append({**item, "shown": loc})
        else:
            key = format_path(clean_loc(loc, data))
            if key in by_path:
                by_path[key]["forms"].append(item["msg"])
                continue
            by_path[key] = {**item, "shown": loc, "type": "union_forms", "forms": [item["msg"]]}
            merged.append(by_path[key])
    return merged


def _kinds_of(name: str) -> list[str]:
    """The component kinds that register ``name`` (read from the source index, nothing imported)."""
    from pfnav.registry import component_index

    return sorted({kind for kind, registered in component_index() if registered == name})


def describe_validation_error(error: Any, data: Any, model: type[BaseModel] | None = None) -> str:
    """The errors of a pydantic ``ValidationError`` as '; '-joined sentences naming each field path (and, for an
    unknown field, the fields ``model`` has there)."""
    sentences = []
    items = _union_forms(error.errors(include_url=False), model, data)
    for item in items[:MAX_REPORTED_ERRORS]:
        path = format_path(clean_loc(item.get("shown", item["loc"]), data))
        kind = item["type"]
        if kind == "union_forms":
            forms = " | ".join(dict.fromkeys(m.removeprefix("Input should be ") for m in item["forms"]))
            sentences.append(f"field `{path}`: expected one of its forms: {forms} (got {describe(item.get('input'))})")
            continue
        ctx = item.get("ctx") or {}
        if kind == "union_tag_invalid":
            tags = [t.strip(" '") for t in str(ctx.get("expected_tags", "")).split(",") if t.strip(" '")]
            tags = [t for t in tags if t != "__never__"]
            close = difflib.get_close_matches(str(ctx.get("tag")), tags, n=1)
            hint = f" Did you mean {close[0]!r}?" if close else ""
            elsewhere = _kinds_of(str(ctx.get("tag")))
            if elsewhere:  # a component of another kind in the wrong place (a term given as the plant, say)
                kinds = " and ".join(("an " if k[0] in "aeiou" else "a ") + k for k in elsewhere)
                hint = f" ({ctx.get('tag')!r} is {kinds}, which does not belong here.){hint}"
            sentences.append(
                f"field `{path}`: unknown type {describe(ctx.get('tag'))}; expected one of {', '.join(tags)}.{hint}"
            )
        elif kind == "union_tag_not_found":
            sentences.append(f"field `{path}`: missing `type:`, which selects the component")
        elif kind == "extra_forbidden":
            sentences.append(_unknown_field(path, item["loc"][-1], known_fields(model, item["loc"][:-1])))
        elif kind == "missing":
            sentences.append(f"field `{path}`: required but missing")
        elif kind in ("value_error", "assertion_error"):
            message = str(item["msg"]).removeprefix("Value error, ")
            sentences.append(message if not item["loc"] else f"field `{path}`: {message}")  # cross-field
        else:
            sentences.append(f"field `{path}`: {item['msg']} (got {describe(item.get('input'))})")
    if len(items) > MAX_REPORTED_ERRORS:
        sentences.append(f"and {len(items) - MAX_REPORTED_ERRORS} more errors")
    return "; ".join(sentences)
