"""Every claim shipped in configs/ has a kind; paper and finding claims quote the paper (issue 7)."""

import pytest

from pfnav.spec.load import load_spec
from tests.conftest import CONFIGS

CONFIG_FILES = sorted(p for p in CONFIGS.glob("*/*.yaml") if not p.name.startswith("_"))


@pytest.mark.parametrize("path", CONFIG_FILES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_every_claim_is_audited(path):
    spec = load_spec(path)
    for index, claim in enumerate(spec.expect):
        where = f"{path.name}: expect[{index}] ({claim.claim})"
        assert claim.kind in ("paper", "check", "finding"), where
        if claim.kind in ("paper", "finding"):
            assert claim.quote and claim.quote.strip(), where
