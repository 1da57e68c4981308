"""Helpers the tests share: import them from here, never from a ``conftest.py``.

``conftest.py`` files hold fixtures only; a helper that two test modules need lives
in this package (``tests.helpers.<family>`` for one family's requests and tables).
"""

from __future__ import annotations

from typing import Any


def assert_verified(result: Any, *, min_samples: int = 1) -> None:
    """Assert a result is feasible and passed its independent check, as scipy's
    ``_assert_success`` does: the outcome and reason are reported before any number.

    Works for every result type: ``feasible``, ``reason`` and ``verification`` are on
    :class:`schemas.common.ResultBase`.
    """
    outcome = getattr(result, "code", None) or getattr(result, "status", None)
    assert result.feasible, f"not feasible ({outcome}): {result.reason}"
    v = result.verification
    assert v is not None, f"feasible but no verification ({outcome}): {result.reason}"
    assert v.passed, f"verification failed: {v.max_residual:.3g} > {v.tolerance:.3g} ({v.method})"
    assert v.samples >= min_samples, f"only {v.samples} samples checked, wanted {min_samples}"
