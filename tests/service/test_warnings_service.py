"""Warnings through the service: the CLI summary prints them, EQUIPOISE_WARN_* sets their
thresholds (CLI and workers alike), the API returns them, and the SVGs carry a note."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from service import files
from service.settings import Settings
from solvers.registry import get_solver
from solvers.warnings import WarningThresholds

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "planar-arm-lin2012.json"


def solve_cli(env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "service.cli", "solve", str(EXAMPLE)],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, **env},
    )


@pytest.mark.subprocess
def test_cli_prints_the_warnings_and_the_settings_move_their_threshold() -> None:
    r = solve_cli({})
    assert r.returncode == 0, r.stderr
    result = json.loads(r.stdout)["result"]
    printed = [line for line in r.stderr.splitlines() if line.startswith("equipoise: warning")]
    assert printed and len(printed) == len(result["warnings"])
    assert all(f"warning {w['code']}: {w['message']}" in r.stderr for w in result["warnings"])
    wide = solve_cli({"EQUIPOISE_WARN_BRACKET_WIDTH": "2.0"})
    assert wide.returncode == 0, wide.stderr
    codes = {w["code"] for w in json.loads(wide.stdout)["result"]["warnings"]}
    assert "attachment_off_link" not in codes and "warning attachment_off_link" not in wide.stderr


def test_settings_build_every_threshold(monkeypatch: Any) -> None:
    monkeypatch.setenv("EQUIPOISE_WARN_RATE_MAX", "5000")
    monkeypatch.setenv("EQUIPOISE_WARN_GRAM_MASS", "20")
    thresholds = Settings().warning_thresholds()
    assert thresholds.rate_max == 5000.0 and thresholds.gram_mass == 20.0
    defaults = WarningThresholds()
    assert thresholds.bracket_width == defaults.bracket_width
    assert set(WarningThresholds.__dataclass_fields__) == {
        name.removeprefix("warn_") for name in Settings.model_fields if name.startswith("warn_")
    }


def test_api_result_carries_the_warnings(client: TestClient) -> None:
    body = json.loads(EXAMPLE.read_text())
    design = client.post("/v1/designs?wait=60", json=body).json()
    assert design["status"] == "succeeded"
    codes = {w["code"] for w in design["result"]["warnings"]}
    assert "attachment_off_link" in codes
    assert design["result"]["code"] is None and design["result"]["feasible"] is True


def test_svg_has_a_warning_note_only_when_warned() -> None:
    solver = get_solver("planar_arm")
    problem = solver.problem.model_validate(json.loads(EXAMPLE.read_text())["problem"])
    result: Any = solver.run(problem)
    assert result.warnings
    svg = files.render("planar_arm", "springs.svg", problem, result).content
    assert b"warnings: attachment_off_link" in svg and svg.rstrip().endswith(b"</svg>")
    clean = result.model_copy(update={"warnings": []})
    assert b"warnings:" not in files.render("planar_arm", "springs.svg", problem, clean).content
