"""Every public function and class of solvers.fit has a docstring (as python-control checks)."""

from __future__ import annotations

import importlib
import inspect

import pytest

MODULES = ["energy", "ideal", "kinematics", "mechanism", "program", "search", "solver", "torques"]


@pytest.mark.parametrize("name", MODULES)
def test_public_objects_have_docstrings(name: str) -> None:
    module = importlib.import_module(f"solvers.fit.{name}")
    assert inspect.getdoc(module)
    missing = [
        attr for attr, obj in vars(module).items()
        if not attr.startswith("_") and (inspect.isfunction(obj) or inspect.isclass(obj))
        and obj.__module__ == module.__name__ and not inspect.getdoc(obj)
    ]
    assert not missing, f"{name}: no docstring on {missing}"
