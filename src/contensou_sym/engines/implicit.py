"""The backward-Euler step of the Contensou–Zhuravlev law at one contact.

An explicit friction force F(k), k = v/(ε|ω|), is stiff near the end of slip
(dF/dv = (3π/8) N f/(ε|ω|) grows without bound as ω → 0) and chatters at any practical step, so
the law is applied *implicitly*, backward Euler in the contact's velocities.  With s, w ≥ 0 the
slip speed and the spin magnitude at the start of the step, a and b the contact's mobilities along
the slip and about the normal (velocity change per unit impulse), P = h a N f and Q = h b N f ε,
the end-of-step velocities solve

    s⁺ = s − P F(k),   w⁺ = w − Q M(k),   k = s⁺/(ε w⁺),

one equation in z = ln k.  F increases and M decreases in k (eqs. 1.3, 1.5), so s⁺(z) decreases
and w⁺(z) increases: both are positive exactly on an interval (z_w, z_s) (w⁺(z_w) = 0,
s⁺(z_s) = 0; ends at ±∞ when s > P or w > Q M(0)), and there

    h(z) = z + ln(ε w⁺(z)) − ln s⁺(z),   h'(z) = 1 + Q k|M'|/w⁺ + P k F'/s⁺ ≥ 1,

runs from −∞ to +∞: one root, the end-of-step k⁺.  Outside, h = −∞ where only w⁺ ≤ 0 (the root
is above) and +∞ where only s⁺ ≤ 0 (below).  Where both are ≤ 0 the interval is empty (z_s ≤ z ≤
z_w) and the contact sticks: s⁺ = w⁺ = 0 under the force and moment (s/P, w/Q) that stop it,
inside the law's rest set (the law has no limit at v = ω = 0, the paper's conclusion 3).

Since h' ≥ 1, one value h(z₀) places the root in [z₀, z₀ − h(z₀)] (or [z₀ − h(z₀), z₀]): the
search starts at the previous step's root (else at k = 1), takes that bracket and closes it by
regula falsi with the Illinois rule (bisection while an end is infinite) until |h| ≤ :data:`Z_TOL`,
which puts z within Z_TOL of the root.  h is nearly linear (h' − 1 is small unless P or Q is
large against s, w), so a step of a sliding contact takes a few values of the law.  Pure pivoting
(s = 0: k = 0, F = 0, M = M(0)) and pure sliding (w = 0: k = ∞, F = 1, M = 0) are one-line cases.

:func:`implicit_solve` is compiled by numba (through :mod:`contensou_sym.numeric`'s ``jit``) and
evaluates the exact law (1.3)/(1.5) (``numeric.friction``'s scalar kernel) or the Padé fits
(1.4)/(1.6); any other law object (``force(k)``, ``moment(k)``, e.g. ``numeric.law(tol)``) runs
the same code as Python (:func:`python_solver`).  No MuJoCo here.
"""

from __future__ import annotations

import math
import types
from typing import Any, Callable

from ..base.args import choice, real
from ..numeric._friction_generated import force_pade_scalar, friction_scalar, moment_pade_scalar
from ..numeric._kernels import jit

__all__ = ["EXACT", "PADE", "Z_RANGE", "Z_TOL", "law_code", "law_values", "implicit_solve",
           "implicit_step", "python_law_values", "python_twin", "python_solver"]

#: law codes of the compiled kernels (any other law runs as Python, :func:`python_twin`)
EXACT, PADE = 0, 1
#: the range of z = ln k searched: F(e^-60) ≈ 1.1e-26, 1 − F(e^60) ≈ 1e-53, the ends of the law
Z_RANGE = (-60.0, 60.0)
#: the search stops at |h(z)| ≤ Z_TOL, which is |z − ln k⁺| ≤ Z_TOL (h' ≥ 1): k⁺ to 1e-12
Z_TOL = 1e-12
_MAX_ITER = 200


def law_code(law: Any) -> int:
    """:data:`EXACT` for "exact", :data:`PADE` for "pade", -1 for an object with ``force(k)``
    and ``moment(k)``; ``ValueError`` naming ``law`` otherwise.

    >>> import types
    >>> law_code("exact"), law_code("pade"), law_code(types.SimpleNamespace(force=abs, moment=abs))
    (0, 1, -1)
    >>> law_code("linear")
    Traceback (most recent call last):
        ...
    ValueError: law must be one of 'exact', 'pade', got 'linear'
    """
    if isinstance(law, str):
        return (EXACT, PADE)[("exact", "pade").index(choice("law", law, ("exact", "pade")))]
    if not (callable(getattr(law, "force", None)) and callable(getattr(law, "moment", None))):
        raise ValueError(f"law must be 'exact', 'pade' or an object with force(k) and moment(k), got {law!r}")
    return -1


@jit
def law_values(code, k):
    """(F(k), M(k)): the exact law (1.3), (1.5) for ``code`` = EXACT, the fits (1.4), (1.6) for PADE.

    At k = 1: (9π/32, 9π/128) = (0.8835729338…, 0.2208932335…) exactly, and the fits
    (3π/(8 + 3π), 3π/(16 + 15π)) = (0.5408836762…, 0.1493060391…):

    >>> print(*(f"{x:.10f}" for x in law_values(EXACT, 1.0)), *(f"{x:.10f}" for x in law_values(PADE, 1.0)))
    0.8835729338 0.2208932335 0.5408836762 0.1493060391
    """
    if code == 1:
        return force_pade_scalar(k), moment_pade_scalar(k)
    return friction_scalar(k)


def python_law_values(law: Any) -> Callable[[int, float], tuple[float, float]]:
    """(code, k) → (F, M) of a law object, for :func:`python_twin` (the code is ignored).

    >>> import types
    >>> values = python_law_values(types.SimpleNamespace(force=lambda k: k / (1 + k), moment=lambda k: 1 / (1 + k)))
    >>> values(EXACT, 1.0), values(PADE, 3.0)
    ((0.5, 0.5), (0.75, 0.25))
    """
    return lambda code, k: (float(law.force(k)), float(law.moment(k)))


def python_twin(kernel: Any, **names: Any) -> Callable:
    """The Python function of a compiled ``kernel`` (its ``py_func``, or itself without numba),
    with the global ``names`` rebound: the same code, run by Python (for a law that numba cannot
    call, ``law_values=python_law_values(law)``).

    The same code as :func:`law_values`, with its global ``friction_scalar`` rebound:

    >>> twin = python_twin(law_values, friction_scalar=lambda k: (k, 1.0))
    >>> twin(EXACT, 2.0)
    (2.0, 1.0)
    """
    fn = getattr(kernel, "py_func", kernel)
    return types.FunctionType(fn.__code__, {**fn.__globals__, **names}, fn.__name__,
                              fn.__defaults__, fn.__closure__)


def python_solver(law: Any) -> Callable:
    """:func:`implicit_solve` run as Python with the ``force(k)``, ``moment(k)`` of a law object.

    With the fits (1.4)/(1.6) as a law object it repeats the compiled Padé step:

    >>> import types
    >>> fits = types.SimpleNamespace(force=force_pade_scalar, moment=moment_pade_scalar)
    >>> ours = python_solver(fits)(0.5, 10.0, 0.1, 0.1, 0.1, 0, math.nan)
    >>> compiled = implicit_solve(0.5, 10.0, 0.1, 0.1, 0.1, PADE, math.nan)
    >>> max(abs(a - b) for a, b in zip(ours[:4], compiled[:4])) < 1e-12
    True
    """
    values = python_law_values(law)
    return python_twin(implicit_solve, _h=python_twin(_h, law_values=values), law_values=values)


@jit
def _h(z, s, w, P, Q, eps, code):
    """(h(z), F, M) at k = e^z: h = z + ln(ε w⁺) − ln s⁺ (module docstring); −inf where only
    w⁺ ≤ 0, +inf where only s⁺ ≤ 0, NaN where both are (the contact sticks)."""
    F, M = law_values(code, math.exp(z))
    sp, wp = s - P * F, w - Q * M
    if sp <= 0.0 and wp <= 0.0:
        return math.nan, F, M
    if wp <= 0.0:
        return -math.inf, F, M
    if sp <= 0.0:
        return math.inf, F, M
    return z + math.log(eps * wp) - math.log(sp), F, M


@jit
def implicit_solve(s, w, P, Q, eps, code, z_guess):
    """End-of-step (s⁺, w⁺, F_eff, M_eff, ln k⁺) of the backward-Euler step (module docstring).

    s, w ≥ 0 slip speed and spin magnitude now; P, Q > 0 the velocity changes per unit F and M
    over the step; ``code`` the law (:func:`law_code`); ``z_guess`` the previous step's ln k⁺
    (NaN or ±inf: none).  F_eff = (s − s⁺)/P and M_eff = (w − w⁺)/Q are the dimensionless force
    and moment applied: F(k⁺), M(k⁺) while the contact slides, inside the rest set when it sticks.

    Pure sliding (w = 0): k = ∞, F = 1, so s⁺ = s − P:

    >>> implicit_solve(1.0, 0.0, 0.25, 0.1, 0.01, EXACT, math.nan)
    (0.75, 0.0, 1.0, 0.0, inf)
    """
    if s <= 0.0 and w <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, -math.inf
    if s <= 0.0:                                    # pure pivot: k = 0, F = 0
        M0 = law_values(code, 0.0)[1]              # M(0)
        wp = max(w - Q * M0, 0.0)
        return 0.0, wp, 0.0, (w - wp) / Q, -math.inf
    if w <= 0.0:                                    # pure slide: k = ∞, F = 1, M = 0
        sp = max(s - P, 0.0)
        return sp, 0.0, (s - sp) / P, 0.0, math.inf
    zmin, zmax = Z_RANGE
    zr = z_guess if zmin < z_guess < zmax else 0.0
    hr, F, M = _h(zr, s, w, P, Q, eps, code)
    if hr != 0.0 and hr == hr:
        if hr > 0.0:                                # the root in [z0 − h0, z0] (h' ≥ 1)
            hi, hhi = zr, hr
            lo = max(zr - hr, zmin)
            zr = lo
            hlo, F, M = _h(lo, s, w, P, Q, eps, code)
            hr = hlo
        else:                                       # ... in [z0, z0 − h0]
            lo, hlo = zr, hr
            hi = min(zr - hr, zmax)
            zr = hi
            hhi, F, M = _h(hi, s, w, P, Q, eps, code)
            hr = hhi
        side = 0
        for _ in range(_MAX_ITER):                  # regula falsi, Anderson–Björck rule
            if hr != hr or abs(hr) <= Z_TOL or hi - lo <= Z_TOL or hlo >= 0.0 or hhi <= 0.0:
                break                               # (the last two: the root at an end of the range)
            if math.isinf(hlo) or math.isinf(hhi):
                zr = 0.5 * (lo + hi)
            else:
                zr = lo + (hi - lo) * (-hlo) / (hhi - hlo)
                if not lo < zr < hi:
                    zr = 0.5 * (lo + hi)
            hr, F, M = _h(zr, s, w, P, Q, eps, code)
            if hr < 0.0:
                if side == -1 and not math.isinf(hlo):
                    g = 1.0 - hr / hlo
                    hhi *= g if g > 0.0 else 0.5
                lo, hlo = zr, hr
                side = -1
            elif hr > 0.0:
                if side == 1 and not math.isinf(hhi):
                    g = 1.0 - hr / hhi
                    hlo *= g if g > 0.0 else 0.5
                hi, hhi = zr, hr
                side = 1
    sp, wp = s - P * F, w - Q * M
    if hr == hr and sp > 0.0 and wp > 0.0:
        return sp, wp, F, M, zr
    return 0.0, 0.0, s / P, w / Q, zr               # no root with both positive: the contact sticks


def implicit_step(s: float, w: float, P: float, Q: float, eps: float, law: Any = "exact",
                  z_guess: float | None = None) -> tuple[float, float, float, float, float]:
    """End-of-step (s⁺, w⁺, F_eff, M_eff, ln k⁺) of the backward-Euler friction step
    (:func:`implicit_solve`, module docstring); ``law`` "exact", "pade" or an object with
    ``force(k)`` and ``moment(k)``; ``z_guess`` the previous step's ln k⁺ (None: search all of
    :data:`Z_RANGE`).

    Sliding and spinning with s = 1/2, w = 10, ε = P = Q = 1/10: mpmath's ``findroot`` on
    k = s⁺/(ε w⁺) with the k ≤ 1 polynomials of (1.3)/(1.5) gives k⁺ = 0.4516627403420…,
    s⁺ = 0.4495034501731…, w⁺ = 9.952192421998…, F = 0.5049654982689…, M = 0.4780757800180…:

    >>> step = implicit_step(0.5, 10.0, 0.1, 0.1, 0.1)
    >>> print(*(f"{x:.10f}" for x in step[:4]), f"{math.exp(step[4]):.10f}")
    0.4495034502 9.9521924220 0.5049654983 0.4780757800 0.4516627403

    Pure pivoting (s = 0) loses Q M(0) = (1/2)(3π/16) of w = 1 (1 − 3π/32 = 0.7054756887…); a
    contact too slow for the step sticks, under (s/P, w/Q):

    >>> print(f"{implicit_step(0.0, 1.0, 0.1, 0.5, 0.01)[1]:.10f}")
    0.7054756887
    >>> implicit_step(0.01, 0.01, 1.0, 1.0, 0.01)[:4]
    (0.0, 0.0, 0.01, 0.01)
    >>> implicit_step(-1.0, 1.0, 0.1, 0.1, 0.01)
    Traceback (most recent call last):
        ...
    ValueError: s must be >= 0, got -1.0
    """

    ss = real("s", s, nonnegative=True)
    ww = real("w", w, nonnegative=True)
    PP = real("P", P, positive=True)
    QQ = real("Q", Q, positive=True)
    ee = real("eps", eps, positive=True)
    zg = math.nan if z_guess is None else real("z_guess", z_guess, finite=False)
    code = law_code(law)
    solve = implicit_solve if code >= 0 else python_solver(law)
    out = solve(ss, ww, PP, QQ, ee, max(code, 0), zg)
    return tuple(float(x) for x in out)
