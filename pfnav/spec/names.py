"""Run names: the run directory under ``--out`` that a spec's ``name`` selects, kept inside ``--out``."""

from __future__ import annotations

import re

_SEGMENT = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.+=,@-]*")
MAX_NAME_SEGMENTS, MAX_SEGMENT_CHARS = 8, 100


def run_name_problem(name: str) -> str | None:
    """Why ``name`` cannot be a run directory inside --out (None if it can): a relative POSIX path of at most
    8 segments, each letters, digits and ``_ . + = , @ -``, not starting with ``.`` or ``-`` (no ``..``,
    no hidden names that could collide with pfnav's temp dirs, no absolute path, no empty segment)."""
    segments = name.split("/")
    if name.startswith("/"):
        return f"expected a relative path inside --out, got the absolute path {name!r}"
    if len(segments) > MAX_NAME_SEGMENTS:
        return f"expected at most {MAX_NAME_SEGMENTS} path segments, got {len(segments)}"
    for segment in segments:
        if segment in ("", ".", ".."):
            return f"expected a relative path of named segments inside --out, got {name!r} (segment {segment!r})"
        if len(segment) > MAX_SEGMENT_CHARS or not _SEGMENT.fullmatch(segment):
            return (f"expected path segments of letters, digits and _ . + = , @ - (not starting with . or -, at "
                    f"most {MAX_SEGMENT_CHARS} characters), got {name[:120]!r}")
    return None


def check_run_name(name: str) -> str:
    """``name`` if it is a safe run name, else ValueError with the reason and how to set it."""
    problem = run_name_problem(name)
    if problem:
        raise ValueError(f"{problem}; set `name:` in the spec or pass --set name=...")
    return name
