r"""The exact pitch curve: the envelope of the cable lines seen in the pulley frame.

Balance. The cable's generalized torque on the arm is :math:`-F\,dx/d\theta`, so
static balance with the load tau (Endo 2010, eq. 2) is :math:`F\,dx = \tau\,d\theta`.
Integrated, it is an energy statement that gives the extension in closed form
(or by inverting a tabulated energy):

.. math:: E(x(\theta)) = E(x_b) + T(\theta) - T(\theta_b), \qquad T = \int \tau\, d\theta

and the signed moment arm is :math:`r = dx/d\theta = \tau / F(x)` (eq. 2). Its
derivatives follow from :math:`x' = r`:

.. math:: r' = \frac{\tau' - F_x r^2}{F}, \qquad
          r'' = \frac{\tau'' - F_{xx} r^3 - 3 F_x r r'}{F}

Geometry. In the pulley frame (base frame turned by +theta, i.e. the paper's
"inversely rotating the spring supporting point P_i", step 5) the anchor is
:math:`P(\theta) = R(\theta) P_0` at polar angle :math:`\beta_0 + \theta` and distance
:math:`\rho = |OP_0|`. The cable line passes through P at distance
:math:`h = |r|` from O; its outward normal makes the angle
:math:`\arccos(h/\rho)` with OP (so the cable makes :math:`\arcsin(h/\rho)` with PO):

.. math:: \phi(\theta) = \beta_0 + \theta - \sigma \arccos(h / \rho)

with :math:`\sigma = \operatorname{sign}\tau` the sense of the cable torque
(+1 counter-clockwise). The lines :math:`n(\phi)\cdot q = h(\phi)` have the support
function h; their envelope (the pitch curve) and its radius of curvature are

.. math:: q = h\,n + h_\phi\, n^\perp, \qquad \rho_c = h + h_{\phi\phi}, \qquad
          h_\phi = \frac{h_\theta}{\phi_\theta}, \quad
          h_{\phi\phi} = \frac{h_{\theta\theta}\phi_\theta
                              - h_\theta \phi_{\theta\theta}}{\phi_\theta^3}

with :math:`\phi_\theta = 1 + r'/S`, :math:`\phi_{\theta\theta} = r''/S + \sigma h r'^2/S^3`,
:math:`S = \sqrt{\rho^2 - h^2}`; everything analytic, no finite differences. The
free cable length is :math:`S^2 / (S + r')`, so :math:`\phi_\theta > 0` is exactly
"the anchor lies beyond the tangent point".
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from solvers.geometry import unit
from solvers.pulley.profile import TorqueProfile
from solvers.pulley.spring import SpringLaw

Array = NDArray[np.float64]

CONDITIONS = ("torque_sign", "slack", "overstretched", "radius", "anchor_inside", "not_convex")
"""Validity conditions in the order they are tested; the first one that fails is reported."""


@dataclass(frozen=True)
class Setup:
    """Everything fixed for one synthesis (SI units, radians)."""

    profile: TorqueProfile
    spring: SpringLaw
    anchor: Array  # P0 in the base frame [m]
    theta_b: float  # boundary angle [rad]
    x_b: float  # extension at theta_b [m]
    sigma: float  # +1: the cable's torque is counter-clockwise (tau > 0)
    half_thickness: float = 0.0

    @property
    def rho(self) -> float:
        """|OP0| [m]."""
        return float(np.hypot(*self.anchor))

    @property
    def beta0(self) -> float:
        """Polar angle of P0 in the base frame [rad]."""
        return float(np.arctan2(self.anchor[1], self.anchor[0]))


@dataclass(frozen=True)
class Pitch:
    """The envelope along theta (arrays of one shape); NaN where it is undefined."""

    theta: Array
    tau: Array
    energy: Array  # spring energy E(x) [J], may leave [0, E_max]
    x: Array
    force: Array
    r: Array  # signed moment arm dx/dtheta [m]
    phi: Array
    phi_t: Array
    rho_c: Array
    points: Array  # (..., 2) pitch points in the pulley frame; (0, 2) without geometry
    normal: Array  # (..., 2) outward normals; (0, 2) without geometry
    radius: Array  # |q| = sqrt(h^2 + h_phi^2), no trigonometry needed

    def margins(self, setup: Setup) -> dict[str, Array]:
        """Each condition's margin (> 0 where it holds), in :data:`CONDITIONS` order."""
        scale = np.max(np.abs(self.tau)) if self.tau.size else 1.0
        slack = 1e-12 * setup.spring.energy_max  # the boundary may sit exactly at a stroke end
        return {
            "torque_sign": setup.sigma * self.tau / (scale or 1.0),
            "slack": self.energy + slack,
            "overstretched": setup.spring.energy_max + slack - self.energy,
            "radius": setup.rho - np.abs(self.r),
            "anchor_inside": self.phi_t,
            "not_convex": self.rho_c - setup.half_thickness,
        }


def pitch(setup: Setup, theta: Array, *, geometry: bool = True) -> Pitch:
    r"""The envelope quantities at ``theta`` [rad] (see the module docstring for the equations).

    With ``geometry`` False the normal angle, the normals and the points are not formed
    (``phi``, ``points`` and ``normal`` are empty): every margin and the radius
    :math:`|q| = \sqrt{h^2 + h_\phi^2}` (n and n-perp are orthonormal) need none of the
    trigonometry, which is most of the cost of a catalogue search.
    """
    prof, law, sig = setup.profile, setup.spring, setup.sigma
    th = np.asarray(theta, dtype=float)
    tau, tau1, tau2 = prof(th), prof(th, 1), prof(th, 2)
    # eq. (2) as F dx = tau dtheta, integrated from the boundary state
    e = law.energy(np.array(setup.x_b)) + prof(th, -1) - prof(np.array(setup.theta_b), -1)
    x = law.extension(e)
    F, Fx, Fxx = law.force(x), law.force(x, 1), law.force(x, 2)
    r = tau / F  # eq. (2)
    r1 = (tau1 - Fx * r**2) / F  # eq. (2) differentiated, x' = r
    r2 = (tau2 - Fxx * r**3 - 3 * Fx * r * r1) / F
    h, h_t, h_tt = sig * r, sig * r1, sig * r2
    rho = setup.rho
    with np.errstate(invalid="ignore", divide="ignore"):
        S = np.sqrt(rho**2 - h**2)
        phi_t = 1 + r1 / S
        phi_tt = r2 / S + sig * h * r1**2 / S**3
        h_p = h_t / phi_t
        h_pp = (h_tt * phi_t - h_t * phi_tt) / phi_t**3
        radius = np.sqrt(h**2 + h_p**2)
        if not geometry:
            none = np.zeros((0, 2))
            return Pitch(th, tau, e, x, F, r, np.zeros(0), phi_t, h + h_pp, none, none, radius)
        phi = setup.beta0 + th - sig * np.arccos(h / rho)
    n = unit(phi)
    nperp = np.stack([-n[..., 1], n[..., 0]], -1)
    pts = h[..., None] * n + h_p[..., None] * nperp
    return Pitch(th, tau, e, x, F, r, phi, phi_t, h + h_pp, pts, n, radius)


def _valid(setup: Setup, theta: Array) -> tuple[NDArray[np.bool_], NDArray[np.intp]]:
    """Validity at ``theta`` and the index of the first failing condition (-1 where valid)."""
    m = pitch(setup, theta).margins(setup)
    bad = np.stack([np.logical_not(v > 0) for v in m.values()])  # NaN counts as failing
    first = np.where(bad.any(0), bad.argmax(0), -1)
    return first < 0, first


SMOOTH_ENDS = ("torque_sign", "slack", "overstretched", "not_convex")
"""Conditions whose crossing leaves the pitch curve finite: their ends are bisected."""

BISECTIONS = 40
"""Halvings of each end's last bracket (1.5e-5 deg / 2^40: to round-off)."""


def _bisect_ends(
    setup: Setup, brackets: list[tuple[float, float]], has: list[bool]
) -> list[tuple[float, float]]:
    """Each (last valid, first invalid) bracket narrowed to where validity is lost.

    The root of the failing margin, found by bisection on validity (both ends in one
    evaluation per halving). A requested range that ends exactly where a margin crosses
    zero (a spring at its free length at the range's end, or a design at the convexity
    limit) then lies inside the interval instead of a grid step beyond its end.
    """
    g = np.array([b[0] for b in brackets])
    f = np.array([b[1] for b in brackets])
    live = np.array(has, dtype=bool)
    if not live.any():
        return brackets
    for _ in range(BISECTIONS):
        mid = 0.5 * (g + f)
        ok, _first = _valid(setup, mid)
        g = np.where(live & ok, mid, g)
        f = np.where(live & ~ok, mid, f)
    return [(float(a), float(b)) for a, b in zip(g, f, strict=True)]


def valid_interval(
    setup: Setup, domain: tuple[float, float], *, spacing: float = np.deg2rad(0.5)
) -> tuple[float, float, tuple[str, float] | None, tuple[str, float] | None]:
    """The largest interval around ``theta_b`` where every condition holds.

    Scans ``domain`` [rad] on a 0.5 deg grid, refines each end three times on a
    32-step grid inside the last step (to about 1.5e-5 deg), then bisects to round-off.
    Returns ``(lo, hi, fail_lo, fail_hi)``, each ``fail`` being ``(condition, theta)``
    or None where the domain itself ends.
    An empty interval (the boundary state is itself invalid) has lo > hi.
    """
    a, b = domain
    n_lo = max(int(np.ceil((setup.theta_b - a) / spacing)), 1)
    n_hi = max(int(np.ceil((b - setup.theta_b) / spacing)), 1)
    grid = np.concatenate(
        [np.linspace(a, setup.theta_b, n_lo + 1), np.linspace(setup.theta_b, b, n_hi + 1)[1:]]
    )
    ok, first = _valid(setup, grid)
    ib = n_lo
    if not ok[ib]:
        name = CONDITIONS[int(first[ib])]
        return setup.theta_b, setup.theta_b - 1.0, (name, setup.theta_b), (name, setup.theta_b)

    brackets: list[tuple[float, float]] = []  # (last valid, first invalid) per side
    ends: list[float] = []
    for direction in (-1, 1):
        bad = np.nonzero(np.logical_not(ok[ib::direction]))[0]
        j = ib + direction * int(bad[0]) if bad.size else -1
        ends.append(float(grid[0] if direction < 0 else grid[-1]))
        brackets.append((float(grid[j - direction]), float(grid[j])) if bad.size else (0.0, 0.0))
    has = [bool(np.any(np.logical_not(ok[: ib + 1]))), bool(np.any(np.logical_not(ok[ib:])))]
    codes = [-1, -1]
    t = np.linspace(0.0, 1.0, 33)
    for _ in range(3):  # both ends at once: one evaluation per round
        sub = np.concatenate([g + (f - g) * t for g, f in brackets])
        sok, sfirst = _valid(setup, sub)
        new = []
        for side, (g, f) in enumerate(brackets):
            part, first_part = sok[33 * side : 33 * side + 33], sfirst[33 * side : 33 * side + 33]
            k = int(np.argmin(part)) if has[side] else 1
            new.append((g + (f - g) * t[k - 1], g + (f - g) * t[k]))
            codes[side] = int(first_part[k])
        brackets = new
    # to round-off only where the curve stays finite at the crossing: at 'radius' (S -> 0)
    # and 'anchor_inside' (phi' -> 0) the pitch points run off to infinity, and an end a
    # grid refinement inside keeps the design sound
    smooth = [h and CONDITIONS[c] in SMOOTH_ENDS for h, c in zip(has, codes, strict=True)]
    bisected = _bisect_ends(setup, brackets, smooth)
    brackets = [b if sm else old for b, old, sm in zip(bisected, brackets, smooth, strict=True)]
    out: list[tuple[float, tuple[str, float] | None]] = []
    for side in (0, 1):
        if has[side]:
            out.append((brackets[side][0], (CONDITIONS[codes[side]], brackets[side][1])))
        else:
            out.append((ends[side], None))
    (lo, fail_lo), (hi, fail_hi) = out
    return lo, hi, fail_lo, fail_hi
