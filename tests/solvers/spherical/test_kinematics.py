"""Numpydoc checks of the documented kinematics API (the registry's docstring test covers
the entry points and checks only that other public objects have a docstring)."""

from __future__ import annotations

import pytest
from numpydoc.validate import validate

from tests.solvers.test_docstrings import CHECKED


@pytest.mark.parametrize("name", ["frames", "iter_frames", "up_angle_range"])
def test_numpydoc(name: str) -> None:
    errors = validate(f"solvers.spherical.kinematics.{name}")["errors"]
    assert [(code, msg) for code, msg in errors if code in CHECKED] == []
