"""The example requests the repo carries (``examples/`` at its root, one per problem type).

Every test and benchmark that reads them goes through here, so the location is written
once. Nothing reads outside the repo: ``../shared/contract/`` is only compared with, in
``tests/test_examples.py``, when it is there.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"


def examples() -> dict[str, dict[str, Any]]:
    """Every example request (a POST /v1/designs body), by file name."""
    found = {p.name: json.loads(p.read_text()) for p in sorted(EXAMPLES.glob("*.json"))}
    if not found:
        raise FileNotFoundError(f"no example requests in {EXAMPLES}")
    return found


def example(name: str) -> dict[str, Any]:
    """One example request by file name, e.g. ``pulley-endo2010-inverted.json``."""
    body: dict[str, Any] = json.loads((EXAMPLES / name).read_text())
    return body
