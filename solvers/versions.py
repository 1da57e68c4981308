"""What a version says: the package's, and a digest of the code each solver family runs.

A stored design's ``solver_version`` names the code that produced it: ``0.1.0+3f2a9c0d41be``
is package 0.1.0 (written once, in ``pyproject.toml``) with a family whose sources hash to
``3f2a9c0d41be``. A family's sources are its package's ``.py`` files and every module of
``solvers/`` and ``schemas/`` they import, followed to the end: imports anywhere in a file
(inside functions too, relative ones resolved), and a module named as a call's argument
(``_foreign("planar_arm", "solvers.planar")``: the ``fit`` family runs the planar solver).
An edit to any of these files gives the family a new version; an edit elsewhere does not.
The closure errs towards more files, never fewer: a version that moves without need costs
nothing, one that stays while the code moved would lie.

The files are read, never imported, with line endings made ``\\n`` and taken in the order of
their module names, so one source gives one digest on any machine and any checkout.
"""

from __future__ import annotations

import ast
import hashlib
import importlib.metadata
import importlib.util
import re
from collections.abc import Iterator, Mapping
from functools import cache
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
"""The directory that holds ``solvers/`` and ``schemas/``."""

FOLLOWED = ("solvers", "schemas")
"""The packages whose modules count as a family's sources when it imports them."""

DIGITS = 12
"""Hex digits of the SHA-256 kept (48 bits: two versions of one family never collide)."""

UNKNOWN = "0+unknown"
"""The package version of a checkout that is not installed (no metadata to read)."""


def package_version() -> str:
    """The installed ``equipoise`` distribution's version, or :data:`UNKNOWN`."""
    try:
        return importlib.metadata.version("equipoise")
    except importlib.metadata.PackageNotFoundError:  # a source tree on sys.path
        return UNKNOWN


@cache
def family_version(module: str, root: Path = ROOT) -> str:
    """``<package version>+<digest>`` for the family (or plugin) ``module`` under ``root``.

    A package version that has a local part already (:data:`UNKNOWN`) takes the digest
    after a dot, so the result stays a PEP 440 version.
    """
    base = package_version()
    return f"{base}{'.' if '+' in base else '+'}{digest(sources(module, root=root))}"


def digest(sources: Mapping[str, bytes]) -> str:
    """The first :data:`DIGITS` hex digits of a SHA-256 over ``sources`` in name order,
    each as its name, its length and its bytes (so no two sets of files hash alike)."""
    sha = hashlib.sha256()
    for name in sorted(sources):
        sha.update(f"{name}\0{len(sources[name])}\0".encode())
        sha.update(sources[name])
    return sha.hexdigest()[:DIGITS]


def sources(module: str, *, root: Path = ROOT) -> dict[str, bytes]:
    """The normalised text of ``module`` (every ``.py`` of a package) and of every module
    of :data:`FOLLOWED` under ``root`` that it imports, directly or not, by module name."""
    found: dict[str, bytes] = {}
    todo = list(_own_files(module, root).items())
    while todo:
        name, path = todo.pop()
        if name in found:
            continue
        text = path.read_bytes()
        found[name] = text.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
        for imported in _imports(name, path.name == "__init__.py", text):
            file = _file(imported, root) if imported.split(".")[0] in FOLLOWED else None
            if file is not None and imported not in found:
                todo.append((imported, file))
    return found


def _own_files(module: str, root: Path) -> dict[str, Path]:
    """The files of ``module`` itself by module name: every ``.py`` of a package, or the
    module's one file. Under ``root`` for a family; where Python finds it for a plugin."""
    file, home = _file(module, root), root
    if file is None:  # an operator's plugin outside the tree
        spec = importlib.util.find_spec(module)
        if spec is None or spec.origin is None:
            raise ModuleNotFoundError(f"no module named {module!r}", name=module)
        file = Path(spec.origin)
        home = file.parents[module.count(".") + (file.name == "__init__.py")]
    files = sorted(file.parent.rglob("*.py")) if file.name == "__init__.py" else [file]
    return {_module_name(p.relative_to(home)): p for p in files}


def _module_name(relative: Path) -> str:
    """``solvers/pulley/__init__.py`` -> ``solvers.pulley``; ``a/b.py`` -> ``a.b``."""
    parts = relative.with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _file(module: str, root: Path) -> Path | None:
    """The file that defines ``module`` under ``root`` (a package's ``__init__.py``)."""
    base = root.joinpath(*module.split("."))
    return next((p for p in (base / "__init__.py", base.with_suffix(".py")) if p.is_file()), None)


@cache  # by text: the families share most of their modules (schemas, solvers.warnings)
def _imports(module: str, is_package: bool, text: bytes) -> frozenset[str]:
    """Every module name the source ``text`` of ``module`` imports or passes to a call,
    and for ``from m import n`` also ``m.n`` (``n`` may be a submodule)."""
    tree = ast.parse(text)
    package = module if is_package else module.rpartition(".")[0]
    named = set(_imported(package, tree))
    if _MODULE_STRING.search(text):  # only then can a call name a module (most files: no)
        named.update(_called_with(tree))
    return frozenset(named)


_MODULE_STRING = re.compile(rb"""["'](?:%s)\.""" % "|".join(FOLLOWED).encode())
"""A string literal that may name a module of :data:`FOLLOWED`."""


def _imported(package: str, tree: ast.AST) -> Iterator[str]:
    """The modules of every import statement in ``tree``, relative ones resolved from
    ``package``. Only statements are visited (an import is one): a third of the time of
    :func:`ast.walk`, which visits every expression too."""
    for node in ast.iter_child_nodes(tree):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # relative: the package, up ``level - 1``
                anchor = package.rsplit(".", node.level - 1)[0]
                base = f"{anchor}.{base}" if base else anchor
            yield base
            yield from (f"{base}.{alias.name}" for alias in node.names)
        elif isinstance(node, (ast.stmt, ast.excepthandler, ast.match_case)):
            yield from _imported(package, node)


def _called_with(tree: ast.AST) -> Iterator[str]:
    """Every dotted name passed as a string to a call in ``tree``."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            yield from (
                arg.value
                for arg in node.args
                if isinstance(arg, ast.Constant)
                and isinstance(arg.value, str)
                and all(part.isidentifier() for part in arg.value.split("."))
            )
