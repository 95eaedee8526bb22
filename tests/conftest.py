import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ROOT / "configs"
SHARED = ROOT.parent / "shared"

os.environ.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))


@pytest.fixture
def root():
    return ROOT


def shipped_configs():
    return sorted(p for p in CONFIGS.rglob("*") if p.suffix in (".yaml", ".toml") and ".expect." not in p.name)
