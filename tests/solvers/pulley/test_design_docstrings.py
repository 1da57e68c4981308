"""Every public function and class of the pulley design modules has a docstring."""

from __future__ import annotations

import importlib
import inspect

import pytest

MODULES = ["solvers.pulley.search", "solvers.pulley.optimize", "solvers.pulley.approx",
           "solvers.pulley.catalogue", "schemas.pulley_design"]


@pytest.mark.parametrize("name", MODULES)
def test_public_objects_have_docstrings(name: str) -> None:
    module = importlib.import_module(name)
    assert inspect.getdoc(module)
    missing = [
        attr for attr, obj in vars(module).items()
        if not attr.startswith("_") and (inspect.isfunction(obj) or inspect.isclass(obj))
        and obj.__module__ == module.__name__ and not inspect.getdoc(obj)
    ]
    assert not missing, f"{name}: no docstring on {missing}"
