"""Regenerate the Python client in ``clients/python`` from this service's OpenAPI document.

``python -m service.openapi_client [--output DIR]``

The document is the app's ``/openapi.json`` for the solvers the product registers (test
plugins named by ``EQUIPOISE_SOLVER_PLUGINS`` are left out), written with sorted keys;
openapi-python-client (the ``[test]`` extra) turns it into a package that installs on its
own (``pip install clients/python``); the files of ``clients/python-handwritten`` (its
README, the events helper) are copied over the generator's. The committed copy must
match what this writes: ``tests/service/test_client.py`` regenerates it into a temporary
folder and compares.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CLIENT_DIR = ROOT / "clients" / "python"
CONFIG = ROOT / "clients" / "openapi-python-client.yaml"
HANDWRITTEN = ROOT / "clients" / "python-handwritten"
"""Files written by hand (the README, ``equipoise_client/events.py``), copied over the
generator's output: openapi-python-client rewrites the whole folder each time."""


def document() -> str:
    """The OpenAPI document of the product's solvers, as canonical JSON text.

    Built in a fresh interpreter without ``EQUIPOISE_SOLVER_PLUGINS``: the registry is
    read once per process, and a test session registers its sleeping plugin.
    """
    env = {k: v for k, v in os.environ.items() if k != "EQUIPOISE_SOLVER_PLUGINS"}
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    code = (
        "import json; from service.main import create_app; "
        "from service.settings import Settings; "
        "app = create_app(Settings(database_url='sqlite://', queue='inline')); "
        "print(json.dumps(app.openapi(), sort_keys=True, indent=1))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, check=True, capture_output=True, text=True
    )
    return out.stdout


def generate(output: Path) -> Path:
    """Write the client package (pyproject.toml, ``equipoise_client/``) to ``output``, with
    the hand-written files of :data:`HANDWRITTEN` in it."""
    exe = shutil.which(
        "openapi-python-client",
        path=os.pathsep.join([str(Path(sys.executable).parent), os.environ.get("PATH", "")]),
    )
    if exe is None:
        raise SystemExit("openapi-python-client is not installed (pip install -e '.[test]')")
    with tempfile.TemporaryDirectory() as tmp:
        spec = Path(tmp) / "openapi.json"
        spec.write_text(document())
        subprocess.run(
            [
                exe,
                "generate",
                "--path",
                str(spec),
                "--config",
                str(CONFIG),
                "--meta",
                "poetry",
                "--output-path",
                str(output),
                "--overwrite",
            ],
            check=True,
            capture_output=True,
            text=True,
        )
    shutil.copytree(
        HANDWRITTEN, output, dirs_exist_ok=True, ignore=shutil.ignore_patterns("__pycache__")
    )
    return output


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--output",
        type=Path,
        default=CLIENT_DIR,
        help="where to write the package (default: clients/python)",
    )
    args = ap.parse_args(argv)
    print(generate(args.output))


if __name__ == "__main__":
    main()
