"""Every public function and class of solvers.planar says what it does (numpydoc style)."""

from __future__ import annotations

import importlib
import inspect

import pytest

MODULES = ["arm", "stiffness", "topology", "design", "check", "search", "solve"]


@pytest.mark.parametrize("name", MODULES)
def test_public_callables_have_docstrings(name: str) -> None:
    module = importlib.import_module(f"solvers.planar.{name}")
    assert module.__doc__
    missing = [
        n for n, obj in vars(module).items()
        if not n.startswith("_") and (inspect.isfunction(obj) or inspect.isclass(obj))
        and obj.__module__ == module.__name__ and not inspect.getdoc(obj)
    ]
    assert missing == []


def test_solvers_have_numpydoc_sections() -> None:
    from solvers.planar import solve_planar_arm, solve_planar_topology

    for fn in (solve_planar_arm, solve_planar_topology):
        doc = inspect.getdoc(fn) or ""
        assert "Parameters\n----------" in doc and "Returns\n-------" in doc
