"""The repo's own examples and conventions, and that they still match the shared contract.

``examples/`` holds one request per problem type; ``docs/conventions.md`` holds the frames,
units and field names. ``../shared/contract/`` beside the clone is the reference: where it
is there, every one of its examples must be in ``examples/`` unchanged and its README's
text must be in ``docs/conventions.md``; where it is not, only that comparison is skipped.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from schemas.designs import build_design_create
from solvers.registry import registry
from tests import contract

SHARED = contract.ROOT.parent / "shared" / "contract"
CONVENTIONS = contract.ROOT / "docs" / "conventions.md"


def _words(text: str) -> str:
    return re.sub(r"\s+", " ", text).strip()


def test_every_problem_type_has_an_example() -> None:
    types = {ex["problem"]["type"] for ex in contract.examples().values()}
    builtin = {t for t, s in registry().items() if s.solve.__module__.startswith("solvers.")}
    assert builtin <= types, f"no example for {sorted(builtin - types)}"


@pytest.mark.parametrize("name", sorted(contract.examples()))
def test_example_is_a_valid_request(name: str) -> None:
    create = build_design_create([s.problem for s in registry().values()])
    create.model_validate(contract.example(name), strict=True)


def test_conventions_cover_frames_units_and_result_fields() -> None:
    text = CONVENTIONS.read_text()
    for heading in ("## Frames and conventions", "## Result fields relied on"):
        assert heading in text
    for word in ("ground_angle_deg", "twist_deg", "pitch_curve", "_deg", "N/m"):
        assert word in text


@pytest.mark.skipif(not SHARED.is_dir(), reason="no ../shared/contract beside the clone")
@pytest.mark.parametrize("path", sorted(SHARED.glob("examples/*.json")), ids=lambda p: p.name)
def test_shared_example_is_kept_unchanged(path: Path) -> None:
    ours = contract.EXAMPLES / path.name
    assert ours.is_file(), f"examples/{path.name} is missing"
    assert json.loads(ours.read_text()) == json.loads(path.read_text())


@pytest.mark.skipif(not SHARED.is_dir(), reason="no ../shared/contract beside the clone")
def test_conventions_contain_the_shared_contract() -> None:
    shared = _words((SHARED / "README.md").read_text())
    assert shared in _words(CONVENTIONS.read_text())
