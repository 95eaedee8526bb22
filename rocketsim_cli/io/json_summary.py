"""The summary contract as JSON (SI keys)."""

from __future__ import annotations

import json
import math


def _clean(v):
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: _clean(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_clean(x) for x in v]
    return v


def summary_json(summary: dict) -> str:
    return json.dumps(_clean(summary), indent=2)
