"""One docstring check for every solver family, walking the registry
(as python-control's ``control/tests/docstrings_test.py`` walks its package).

- Every registered problem type's entry point is ``solve_<type>``, exported from its
  family's package, with a numpydoc docstring whose Parameters, Returns and
  References sections validate.
- Every public function and class of every module under ``solvers/`` has a docstring.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil

import pytest
from numpydoc.validate import validate

import solvers
from solvers.registry import FAMILIES, registry

CHECKED = {"GL08", "PR01", "PR02", "PR07", "RT01", "SS01", "SS03", "YD01"}
"""No docstring, undocumented or unknown parameters, a parameter without a type, no Returns."""

TYPES = sorted(t for t, s in registry().items() if s.solve.__module__.startswith("solvers."))


def _modules() -> list[str]:
    return sorted(m.name for m in pkgutil.walk_packages(solvers.__path__, "solvers."))


@pytest.mark.parametrize("problem_type", TYPES)
def test_entry_point_is_named_for_its_type_and_exported(problem_type: str) -> None:
    fn = registry()[problem_type].solve
    assert fn.__name__ == f"solve_{problem_type}"
    family = next(f for f in FAMILIES if fn.__module__.startswith(f + "."))
    assert getattr(importlib.import_module(family), fn.__name__) is fn


@pytest.mark.parametrize("problem_type", TYPES)
def test_entry_point_numpydoc_with_references(problem_type: str) -> None:
    fn = registry()[problem_type].solve
    name = f"{fn.__module__}.{fn.__qualname__}"
    errors = [(code, msg) for code, msg in validate(name)["errors"] if code in CHECKED]
    assert errors == []
    doc = inspect.getdoc(fn) or ""
    assert "References\n----------" in doc and ".. [1]" in doc, f"{name}: no References"


@pytest.mark.parametrize("name", _modules())
def test_public_objects_have_docstrings(name: str) -> None:
    module = importlib.import_module(name)
    assert inspect.getdoc(module), f"{name}: no module docstring"
    missing = [
        attr
        for attr, obj in vars(module).items()
        if not attr.startswith("_")
        and (inspect.isfunction(obj) or inspect.isclass(obj))
        and obj.__module__ == module.__name__
        and not inspect.getdoc(obj)
    ]
    assert not missing, f"{name}: no docstring on {missing}"
