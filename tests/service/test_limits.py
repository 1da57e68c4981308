"""Work bounded per request, checked at POST with a 422 naming the field (issue 19.3)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from fastapi.testclient import TestClient

from service.main import create_app
from service.settings import Settings

EXAMPLES = Path(__file__).parents[2] / "examples"


def _five_bar(points: int, pulleys: int = 2) -> dict[str, Any]:
    body = json.loads((EXAMPLES / "five-bar-endo2010.json").read_text())
    pulley = json.loads((EXAMPLES / "pulley-endo2010-inverted.json").read_text())["problem"]
    joint = {k: pulley[k] for k in ("range_deg", "spring", "anchor", "boundary", "method")}
    body["problem"]["pulleys"] = [{**joint, "points": points}] * pulleys
    return body


def test_five_bar_bounds_the_sum_of_its_pulleys_points(tmp_path: Path) -> None:
    # Before: the largest pulley's points were checked, so 16 x 100,000 points passed a
    # 100,000-point limit (and stored a 311 MB result).
    settings = Settings(
        database_url=f"sqlite:///{tmp_path / 'l.db'}", queue="inline", workers=1, max_points=100
    )
    with TestClient(create_app(settings)) as client:
        r = client.post("/v1/designs", json=_five_bar(points=60))
        assert r.status_code == 422, r.text
        [err] = r.json()["errors"]
        assert err["field"] == "problem.pulleys" and err["kind"] == "limit_exceeded"
        assert "120 points exceed this service's limit of 100" in err["message"]
        assert client.post("/v1/designs", json=_five_bar(points=50)).status_code == 202
