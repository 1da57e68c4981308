"""Numpydoc checks of the family's entry points (as control/tests/docstrings_test.py)."""

from __future__ import annotations

import importlib
import inspect

import pytest
from numpydoc.validate import validate

ENTRY_POINTS = [
    "solvers.spherical.chain.solve",
    "solvers.spherical.substitution.solve",
    "solvers.spherical.composition.solve",
    "solvers.spherical.kinematics.frames",
    "solvers.spherical.kinematics.iter_frames",
    "solvers.spherical.kinematics.up_angle_range",
]
CHECKED = {"GL08", "PR01", "PR02", "PR07", "RT01", "SS01", "SS03", "YD01"}
"""No docstring, undocumented or unknown parameters, parameter without a type, no Returns."""


@pytest.mark.parametrize("name", ENTRY_POINTS)
def test_numpydoc(name: str) -> None:
    errors = [(code, msg) for code, msg in validate(name)["errors"] if code in CHECKED]
    assert errors == []


@pytest.mark.parametrize(
    "module", ["chain", "substitution", "composition", "kinematics", "energy"]
)
def test_every_public_function_has_a_docstring(module: str) -> None:
    mod = importlib.import_module(f"solvers.spherical.{module}")
    missing = [name for name, fn in inspect.getmembers(mod, inspect.isfunction)
               if fn.__module__ == mod.__name__ and not name.startswith("_") and not fn.__doc__]
    assert missing == []
