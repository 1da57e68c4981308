"""The API contract's example requests (``../shared/contract/examples`` beside the repo).

Every test and benchmark that reads them goes through here, so the location is
written once. A missing folder is an error, never an empty (skipped) parametrization.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

EXAMPLES = Path(os.environ.get(
    "EQUIPOISE_CONTRACT_EXAMPLES",
    Path(__file__).resolve().parents[2] / "shared" / "contract" / "examples",
))


def examples() -> dict[str, dict[str, Any]]:
    """Every example request (a POST /v1/designs body), by file name."""
    if not EXAMPLES.is_dir():
        raise FileNotFoundError(f"contract examples not found at {EXAMPLES} "
                                "(set EQUIPOISE_CONTRACT_EXAMPLES)")
    return {p.name: json.loads(p.read_text()) for p in sorted(EXAMPLES.glob("*.json"))}


def example(name: str) -> dict[str, Any]:
    """One example request by file name, e.g. ``pulley-endo2010-inverted.json``."""
    body: dict[str, Any] = json.loads((EXAMPLES / name).read_text())
    return body
