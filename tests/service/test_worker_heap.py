"""A worker settles its heap between designs (service.jobs.run.settle_heap).

Run in a fresh interpreter, so that freezing its heap cannot change how this test
process collects garbage.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tests.contract import EXAMPLES, ROOT

pytestmark = [pytest.mark.slow, pytest.mark.subprocess]

_SCRIPT = """
import gc, json, sys
from pathlib import Path
from service import files
from service.jobs.run import settle_heap
from solvers.registry import get_solver

problem_json = json.loads(Path(sys.argv[1]).read_text())["problem"]
solver = get_solver(problem_json["type"])
problem = solver.problem.model_validate(problem_json)
result = solver.result.model_validate(solver.run(problem))
files.render_all(problem_json["type"], problem, result, problem_json,
                 result.model_dump(mode="json"), max_bytes=10**9)
walked_before = len(gc.get_objects())  # what a full collection walks
settle_heap()
walked_after = len(gc.get_objects())

class Node:
    pass

a, b = Node(), Node()
a.other, b.other = b, a  # a cycle made after the freeze: only the collector frees it
del a, b
print(json.dumps({"before": walked_before, "after": walked_after, "frozen": gc.get_freeze_count(),
                  "cycle_freed": gc.collect()}))
"""


def test_a_settled_heap_is_left_out_of_collections_and_new_cycles_are_still_freed() -> None:
    example = EXAMPLES / "pulley-endo2010-inverted.json"
    out = subprocess.run(
        [sys.executable, "-c", _SCRIPT, str(example)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    got = json.loads(out.stdout.strip().splitlines()[-1])
    # matplotlib, OCP and ezdxf have drawn the files: a large heap, nearly all of it frozen
    assert got["before"] > 100_000
    assert got["after"] < got["before"] / 50
    assert got["frozen"] > 0.9 * got["before"]
    assert got["cycle_freed"] >= 2
