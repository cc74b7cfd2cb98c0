"""One-paragraph, traceback-free errors for bad input: file, field path, what was expected, what was found."""

from __future__ import annotations

import difflib
import reprlib
from collections.abc import Sequence
from typing import Any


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


def describe_validation_error(error: Any, data: Any) -> str:
    """The errors of a pydantic ``ValidationError`` as '; '-joined sentences naming each field path."""
    sentences = []
    items = error.errors(include_url=False)
    for item in items[:MAX_REPORTED_ERRORS]:
        path = format_path(clean_loc(item["loc"], data))
        kind = item["type"]
        ctx = item.get("ctx") or {}
        if kind == "union_tag_invalid":
            tags = [t.strip(" '") for t in str(ctx.get("expected_tags", "")).split(",") if t.strip(" '")]
            tags = [t for t in tags if t != "__never__"]
            close = difflib.get_close_matches(str(ctx.get("tag")), tags, n=1)
            hint = f" Did you mean {close[0]!r}?" if close else ""
            sentences.append(
                f"field `{path}`: unknown type {describe(ctx.get('tag'))}; expected one of {', '.join(tags)}.{hint}"
            )
        elif kind == "union_tag_not_found":
            sentences.append(f"field `{path}`: missing `type:`, which selects the component")
        elif kind == "extra_forbidden":
            sentences.append(f"field `{path}`: unknown field (not part of the spec here)")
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
