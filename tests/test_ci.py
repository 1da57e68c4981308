""".ci/run runs the README's Quick start commands, verbatim and in order."""

from __future__ import annotations

import re

from tests.contract import ROOT


def test_ci_runs_the_readme_commands() -> None:
    readme = (ROOT / "README.md").read_text()
    quick_start = readme.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    blocks = [b.splitlines() for b in re.findall(r"```sh\n(.*?)```", quick_start, re.S)]
    documented = next(b for b in blocks if "constraints.txt" in b[0])
    run = (ROOT / ".ci" / "run").read_text().splitlines()
    commands = [line for line in run if line.startswith(("python3 -m venv", ".venv/"))]
    assert commands == documented
