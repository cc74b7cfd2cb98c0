"""``pfnav claims RUN_DIR``: evaluate a spec's claims on the results a run already wrote, without simulating
(a claim added to a finished sweep costs no new integration)."""

from __future__ import annotations

import json
import time
from pathlib import Path

import yaml

from pfnav.analysis.claims import evaluate, points_from_sweep_csv
from pfnav.output import is_pfnav_run_dir, run_lock, spec_hash, write_text_atomic
from pfnav.spec.errors import SpecError
from pfnav.spec.load import load_raw
from pfnav.spec.model import spec_to_dict, validate_spec

# What claims may change without changing the results they read (``figures`` only draws them).
NOT_RESULTS = ("expect", "description", "figures", "extends")


def recheck(run_dir: Path, config: Path | None = None, overrides: list[str] | None = None):
    """The claims of ``config`` (default: the run's own config.yaml) on ``run_dir``'s metrics.json and
    sweep.csv; claims.json is rewritten, and with ``config`` the run's config.yaml gets its claims and the
    manifest its new spec hash (so ``pfnav run CONFIG --resume`` sees a finished run). The rest of
    ``config`` must equal the run's resolved spec: claims read results of that spec only."""
    run_dir = Path(run_dir)
    if not is_pfnav_run_dir(run_dir):
        raise SpecError(str(run_dir), "not a run directory pfnav wrote (expected its manifest.json, config.yaml and "
                                      "metrics.json)")
    recorded = yaml.safe_load((run_dir / "config.yaml").read_text())
    if config is None:
        data, source = recorded, str(run_dir / "config.yaml")
    else:
        data, _ = load_raw(config, overrides)
        data["name"] = recorded.get("name")  # the run directory's, whatever the file is called
        source = str(config)
    spec = validate_spec(data, source)
    resolved = spec_to_dict(spec)
    differ = sorted(k for k in {*resolved, *recorded} - set(NOT_RESULTS) if resolved.get(k) != recorded.get(k))
    if differ:
        raise SpecError(source, f"the spec differs from the one that ran in {run_dir} in {', '.join(differ)}; "
                                "claims can be re-evaluated only on the results of the same spec (change only "
                                "`expect:`, or run it again)")
    with run_lock(run_dir):
        return _recheck(run_dir, spec, resolved, recorded, config is not None)


def _recheck(run_dir: Path, spec, resolved: dict, recorded: dict, new_claims: bool):
    from pfnav.runner import RunOutcome

    out = run_dir.parents[len(Path(spec.name).parts) - 1]
    metrics = json.loads((run_dir / "metrics.json").read_text())
    points = None
    if spec.sweep is not None:
        points = points_from_sweep_csv(run_dir / "sweep.csv", list(spec.sweep.paths))
    claims = [evaluate(claim, metrics, points, out) for claim in spec.expect]
    write_text_atomic(run_dir / "claims.json", json.dumps([c.as_dict() for c in claims], indent=2))
    if new_claims and resolved != recorded:
        write_text_atomic(run_dir / "config.yaml", yaml.safe_dump(resolved, sort_keys=False))
        manifest = json.loads((run_dir / "manifest.json").read_text())
        manifest.update(spec_hash=spec_hash(resolved), claims_rechecked=time.strftime("%Y-%m-%dT%H:%M:%SZ",
                                                                                       time.gmtime()))
        write_text_atomic(run_dir / "manifest.json", json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return RunOutcome(spec.name, run_dir, spec, metrics, points, claims)
