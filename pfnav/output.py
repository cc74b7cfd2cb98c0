"""Run directories: written to a temp dir then renamed, so a run dir is never left half-written."""

from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import json
import os
import shutil
import time
from importlib import metadata
from pathlib import Path

import numpy as np
import yaml

from pfnav import __version__
from pfnav.spec.errors import SpecError
from pfnav.spec.names import run_name_problem

PACKAGES = ("numpy", "scipy", "pydantic", "PyYAML", "typer", "matplotlib", "jax", "jaxlib", "ml_dtypes")


def prepare_out(out: Path) -> Path:
    """The output root, created if missing; a file or an uncreatable path there is bad input."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise SpecError(str(out), "--out: expected a directory for the run directories, found a file")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        if exc.errno in (errno.ENOSPC, errno.EDQUOT, errno.EIO):
            raise  # the machine's trouble, not the input's: a failed run (exit 3)
        raise SpecError(str(out), f"--out: cannot create the output directory ({exc.strerror})") from None
    return out


def run_dir_for(out: Path, name: str) -> Path:
    """``out/name``, refused unless ``name`` is a safe relative path that stays inside ``out``, also after
    following any symbolic link already on the way."""
    problem = run_name_problem(name)
    if problem:
        raise SpecError(str(out), f"field `name`: {problem}")
    final = Path(out) / name
    if not final.resolve().is_relative_to(Path(out).resolve()):
        raise SpecError(str(final), f"field `name`: {name!r} leads outside --out {out} through a symbolic link")
    return final


def is_pfnav_run_dir(path: Path) -> bool:
    """Whether ``path`` is a run directory pfnav wrote: it holds the manifest.json that :func:`manifest` makes."""
    manifest_path = path / "manifest.json"
    try:
        if not manifest_path.is_file() or manifest_path.stat().st_size > 1_000_000:
            return False
        data = json.loads(manifest_path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    return isinstance(data, dict) and {"pfnav_version", "spec_hash", "created"} <= set(data)


def _nested_run(path: Path) -> Path | None:
    """A run directory of another run inside ``path`` (its subfolders hold a manifest.json), if any."""
    for folder, subfolders, files in os.walk(path):
        subfolders[:] = [d for d in subfolders if not (Path(folder) / d).is_symlink()]
        if "manifest.json" in files and Path(folder) != path:
            return Path(folder)
    return None


def ensure_writable(final: Path, force: bool) -> None:
    """Refuse to touch ``final`` unless it is new, or ``force`` is set and pfnav itself created it."""
    if final.is_symlink():
        raise SpecError(str(final), "the run directory is a symbolic link; pfnav replaces only run directories it "
                                    "created itself (remove the link or choose another name or --out)")
    if not final.exists():
        return
    if not force:
        raise SpecError(str(final), "the run directory already exists; pass --force to replace it")
    if not final.is_dir() or not is_pfnav_run_dir(final):
        raise SpecError(str(final), "--force replaces only a run directory pfnav created (one with its "
                                    "manifest.json), and this path is not one; move or delete it yourself, or "
                                    "choose another name or --out")
    nested = _nested_run(final)
    if nested is not None:
        raise SpecError(str(final), f"--force would also delete the run directory {nested} inside it; move it "
                                    "or choose another name")


@contextlib.contextmanager
def run_lock(final: Path):
    """Hold the lock of run directory ``final`` (a POSIX lock on ``.<name>.lock`` beside it, holding the owner's
    pid) while a run writes it; a second run is refused while the first lives. The OS drops the lock when
    its owner dies, so the lock of a killed run is taken over; forked workers do not inherit it."""
    try:
        final.parent.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        raise SpecError(str(final), "field `name`: a folder on the way to the run directory is a file") from None
    lock_path = final.parent / f".{final.name}.lock"
    while True:
        fd = os.open(lock_path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            owner = os.pread(fd, 32, 0).decode(errors="replace").strip() or "unknown"
            os.close(fd)
            raise SpecError(str(final), f"another pfnav run (pid {owner}) is writing this run directory now; "
                                        f"wait for it to finish or choose another name or --out") from None
        try:
            current = os.stat(lock_path).st_ino
        except FileNotFoundError:
            current = None
        if current == os.fstat(fd).st_ino:
            break
        os.close(fd)  # the previous owner removed this lock file between our open and lock: take the new one
    try:
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield lock_path
    finally:
        with contextlib.suppress(OSError):
            os.unlink(lock_path)
        os.close(fd)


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
    """The commit of the repository pfnav itself is in (None outside one), whatever the working directory."""
    from pfnav.plugins import pfnav_state

    return pfnav_state()["commit"]


def manifest(spec_data: dict, seed: int, wall_time: float, files: list[str], workers: int | None = None,
             overrides: list[str] | None = None) -> dict:
    """Provenance of a run: versions, spec hash, the spec files and the ``--set`` overrides applied on them;
    pfnav's and every imported plugin's version, commit and dirty flag, each from its own repository."""
    from pfnav.plugins import imported_plugins, pfnav_state, plugin_state

    versions = {}
    for name in PACKAGES:
        with contextlib.suppress(metadata.PackageNotFoundError):
            versions[name] = metadata.version(name)
    return {
        "pfnav_version": __version__,
        "spec_hash": spec_hash(spec_data),
        "seed": seed,
        "git_commit": git_commit(),
        "pfnav": pfnav_state(),
        "plugins": [plugin_state(p) for p in imported_plugins()],
        "packages": versions,
        # the engine asked for (--engine / PFNAV_ENGINE over sim.engine): numpy and compiled differ in the last bits
        "engine": os.environ.get("PFNAV_ENGINE") or (spec_data.get("sim") or {}).get("engine", "auto"),
        "wall_time_s": round(wall_time, 3),
        "created": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "spec_files": files,
        "overrides": list(overrides or []),
        "workers": workers,
    }
