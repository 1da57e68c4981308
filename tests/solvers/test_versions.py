"""A family's version moves with its own code and the code it runs, and with nothing else."""

from __future__ import annotations

import importlib.metadata
import shutil
from pathlib import Path

import pytest

from solvers import versions
from solvers.registry import FAMILIES, get_solver
from solvers.versions import ROOT, digest, family_version, package_version, sources


@pytest.fixture(scope="module")
def tree(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A copy of ``solvers/`` and ``schemas/`` elsewhere (another checkout)."""
    root = tmp_path_factory.mktemp("checkout")
    for package in versions.FOLLOWED:
        shutil.copytree(
            ROOT / package, root / package, ignore=shutil.ignore_patterns("__pycache__")
        )
    return root


def _digests(root: Path) -> dict[str, str]:
    return {family: digest(sources(family, root=root)) for family in FAMILIES}


def _edited(tree: Path, tmp_path: Path, relative: str) -> Path:
    """A copy of ``tree`` with one byte of ``relative`` changed."""
    root = tmp_path / "edited"
    shutil.copytree(tree, root)
    path = root / relative
    text = path.read_bytes()
    path.write_bytes(text[:-1] + (b" " if text[-1:] != b" " else b"\n"))
    return root


def test_the_same_source_elsewhere_has_the_same_digest(tree: Path) -> None:
    assert _digests(tree) == _digests(ROOT)


def test_line_endings_do_not_change_a_digest(tree: Path, tmp_path: Path) -> None:
    root = tmp_path / "crlf"
    shutil.copytree(tree, root)
    for path in root.rglob("*.py"):
        path.write_bytes(path.read_bytes().replace(b"\n", b"\r\n"))
    assert _digests(root) == _digests(tree)


def test_a_byte_in_a_family_changes_that_family_only(tree: Path, tmp_path: Path) -> None:
    before = _digests(tree)
    after = _digests(_edited(tree, tmp_path, "solvers/pulley/envelope.py"))
    assert {f for f in FAMILIES if after[f] != before[f]} == {"solvers.pulley"}


def test_a_family_that_runs_another_changes_with_it(tree: Path, tmp_path: Path) -> None:
    # spring_fit starts from the planar solver's zero-free-length design (fit/ideal.py
    # asks the registry for it, naming its family to the call).
    before = _digests(tree)
    after = _digests(_edited(tree, tmp_path, "solvers/planar/balance.py"))
    assert {f for f in FAMILIES if after[f] != before[f]} == {"solvers.planar", "solvers.fit"}


def test_a_shared_module_changes_every_family_that_imports_it(tree: Path, tmp_path: Path) -> None:
    before = _digests(tree)
    after = _digests(_edited(tree, tmp_path, "solvers/verify.py"))
    assert all(after[f] != before[f] for f in FAMILIES)


def test_a_family_has_its_schemas_and_not_the_service() -> None:
    names = set(sources("solvers.spherical"))
    assert {"solvers.spherical.chain", "schemas.spherical", "solvers.verify"} <= names
    assert not any(n.startswith(("service", "solvers.pulley")) for n in names)


def test_the_registry_gives_each_type_its_family_version() -> None:
    for family, types in FAMILIES.items():
        version = family_version(family)
        assert version == f"{package_version()}+{digest(sources(family))}"
        assert {get_solver(t).version for t in types} == {version}


def test_a_plugin_outside_the_tree_is_digested_where_python_finds_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "my_plugin.py").write_text("from solvers.verify import residual_verification\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    assert set(sources("my_plugin")) >= {"my_plugin", "solvers.verify", "schemas.common"}


def test_an_uninstalled_checkout_says_so(tree: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def missing(name: str) -> str:
        raise importlib.metadata.PackageNotFoundError(name)

    monkeypatch.setattr(importlib.metadata, "version", missing)
    assert package_version() == "0+unknown"
    # The tree's own copy, so the cached versions of ROOT stay those of the installed package.
    assert family_version("solvers.pulley", tree) == (
        f"0+unknown.{digest(sources('solvers.pulley', root=tree))}"
    )


def test_imports_in_functions_relative_or_named_to_a_call_are_followed(tmp_path: Path) -> None:
    family = tmp_path / "solvers" / "family"
    family.mkdir(parents=True)
    files = {
        "__init__.py": "",
        "unused.py": "",
        "deeper.py": "x = 1\n",
        "named.py": "",
        "shared.py": "def f():\n    if True:\n        from .deeper import x\n",
        "family/__init__.py": "import importlib\nfrom .. import shared\n"
        "importlib.import_module('solvers.named')\n",
    }
    for name, text in files.items():
        (tmp_path / "solvers" / name).write_text(text)
    assert set(sources("solvers.family", root=tmp_path)) == {
        "solvers",
        "solvers.family",
        "solvers.shared",
        "solvers.deeper",
        "solvers.named",
    }
