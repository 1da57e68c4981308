"""Build the ``verification`` block from residuals computed by an independent route.

Each solver family computes its residuals its own independent way (a statics
simulation, finite differences of a point-mass potential, ...); this module only
turns those numbers into the common :class:`schemas.common.Verification`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from schemas.common import Verification


def residual_verification(
    residual: ArrayLike,
    *,
    scale: float,
    relative_to: str,
    method: str,
    tolerance: float,
    unit: str = "N m",
    energy: ArrayLike | None = None,
    energy_tolerance: float | None = None,
) -> Verification:
    r"""Summarize residual torques (any shape; every entry counts) as a Verification.

    Parameters
    ----------
    residual : array_like
        Residual joint torques [``unit``], e.g. spring torque minus desired torque.
    scale : float
        The torque the residuals are divided by (e.g. max |tau|); must be > 0.
    relative_to : str
        What ``scale`` is, in words.
    method : str
        The independent route, in a sentence.
    tolerance : float
        Largest accepted ``max |residual| / scale``.
    energy : array_like, optional
        Total potential energy at the same samples [J]; its spread is reported and,
        when ``energy_tolerance`` is given, must be within it for ``passed``.
    """
    res = np.abs(np.asarray(residual, dtype=float)).ravel()
    if scale <= 0 or not np.isfinite(scale):
        raise ValueError("scale must be positive and finite")
    finite = bool(np.all(np.isfinite(res))) and res.size > 0
    max_abs = float(res.max()) if finite else float("inf")
    rms_abs = float(np.sqrt(np.mean(res**2))) if finite else float("inf")
    spread = None
    passed = finite and max_abs / scale <= tolerance
    if energy is not None:
        e = np.asarray(energy, dtype=float).ravel()
        spread = float(e.max() - e.min()) if e.size and np.all(np.isfinite(e)) else float("inf")
        if energy_tolerance is not None:
            passed = passed and spread <= energy_tolerance
    # JSON cannot carry inf; a non-finite residual is reported as a huge number and fails.
    big = 1e300
    return Verification(
        method=method,
        samples=int(res.size),
        max_residual=min(max_abs / scale, big),
        rms_residual=min(rms_abs / scale, big),
        relative_to=relative_to,
        scale=float(scale),
        unit=unit,
        max_residual_abs=min(max_abs, big),
        energy_spread=None if spread is None else min(spread, big),
        tolerance=tolerance,
        passed=bool(passed),
    )
