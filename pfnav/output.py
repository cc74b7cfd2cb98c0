"""Run directories: written to a temp dir then renamed, so a run dir is never left half-written."""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import subprocess
import time
from importlib import metadata
from pathlib import Path

import numpy as np
import yaml

from pfnav import __version__
from pfnav.spec.errors import SpecError

PACKAGES = ("numpy", "scipy", "pydantic", "PyYAML", "typer", "matplotlib")


def run_dir_for(out: Path, name: str) -> Path:
    return Path(out) / name


def ensure_writable(final: Path, force: bool) -> None:
    if final.exists() and not force:
        raise SpecError(str(final), "the run directory already exists; pass --force to replace it")


@contextlib.contextmanager
def atomic_dir(final: Path, force: bool):
    """Yield a temp dir beside ``final``; on success it replaces ``final`` in one rename."""
    ensure_writable(final, force)
    final.parent.mkdir(parents=True, exist_ok=True)
    tmp = final.parent / f".{final.name}.tmp-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    if final.exists():
        old = final.parent / f".{final.name}.old-{os.getpid()}"
        final.rename(old)
        tmp.rename(final)
        shutil.rmtree(old, ignore_errors=True)
    else:
        tmp.rename(final)


def write_text_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    tmp.write_text(text)
    os.replace(tmp, path)


def write_csv(path: Path, columns: list[str], table: np.ndarray) -> None:
    """Round-trip-exact CSV (17 significant digits), so equal arrays give equal bytes."""
    np.savetxt(path, table, delimiter=",", header=",".join(columns), comments="", fmt="%.17g")


def read_csv(path: Path) -> dict[str, np.ndarray]:
    """A numeric CSV written by :func:`write_csv` as ``{column: array}``."""
    with open(path) as handle:
        columns = handle.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.size == 0:
        data = np.empty((0, len(columns)))
    return {name: data[:, i] for i, name in enumerate(columns)}


def write_json(path: Path, data) -> None:
    path.write_text(json.dumps(data, indent=2, sort_keys=True, allow_nan=False) + "\n")


def write_yaml(path: Path, data) -> None:
    path.write_text(yaml.safe_dump(data, sort_keys=False))


def spec_hash(spec_data: dict) -> str:
    canonical = json.dumps(spec_data, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canonical.encode()).hexdigest()


def git_commit() -> str | None:
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5, check=False)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None


def manifest(spec_data: dict, seed: int, wall_time: float, files: list[str], workers: int | None = None) -> dict:
    versions = {}
    for name in PACKAGES:
        with contextlib.suppress(metadata.PackageNotFoundError):
            versions[name] = metadata.version(name)
    return {
        "pfnav_version": __version__,
        "spec_hash": spec_hash(spec_data),
        "seed": seed,
        "git_commit": git_commit(),
        "packages": versions,
        "wall_time_s": round(wall_time, 3),
        "created": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "spec_files": files,
        "workers": workers,
    }
