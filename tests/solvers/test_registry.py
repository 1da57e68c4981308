"""The registry imports a family only when one of its types is used, and reads no
environment: plugins are handed to it (``register_plugins``)."""

from __future__ import annotations

import json

from solvers.registry import FAMILIES, get_solver
from tests.helpers.imports import imported_by, printed_by

FAMILY_SCHEMAS = {
    m
    for types in FAMILIES.values()
    for t in types
    for m in (get_solver(t).problem.__module__, get_solver(t).result.__module__)
}
"""Every built-in family's schema modules (schemas.pulley, schemas.planar, ...)."""


def test_importing_the_registry_imports_no_family() -> None:
    loaded = imported_by("import solvers.registry")
    assert FAMILY_SCHEMAS and not FAMILY_SCHEMAS & loaded, sorted(FAMILY_SCHEMAS & loaded)
    assert not {m for m in loaded for f in FAMILIES if m == f or m.startswith(f + ".")}


def test_one_type_imports_only_its_family_schema() -> None:
    loaded = imported_by("from solvers.registry import get_solver\nget_solver('spherical_chain')")
    assert FAMILY_SCHEMAS & loaded == {"schemas.spherical"}


def test_plugins_are_registered_not_read_from_the_environment() -> None:
    out = printed_by(
        "import json\nfrom solvers import registry\n"
        "before = sorted(registry.registry())\n"
        "registry.register_plugins(['tests.service.plugin_solvers'])\n"
        "print(json.dumps([before, sorted(registry.registry())]))",
        env={"EQUIPOISE_SOLVER_PLUGINS": "tests.service.plugin_solvers"},
    )
    before, after = json.loads(out)
    assert "test_sleep" not in before and set(after) - set(before) == {"test_sleep"}
