"""The backward-Euler step of the Contensou–Zhuravlev law at one contact.

An explicit friction force F(k), k = v/(ε|ω|), is stiff near the end of slip
(dF/dv = (3π/8) N f/(ε|ω|) grows without bound as ω → 0) and chatters at any practical step, so
the law is applied *implicitly*, backward Euler in the contact's velocities.  With s, w ≥ 0 the
slip speed and the spin magnitude at the start of the step, a and b the contact's mobilities along
the slip and about the normal (velocity change per unit impulse), P = h a N f and Q = h b N f ε,
the end-of-step velocities solve

    s⁺ = s − P F(k),   w⁺ = w − Q M(k),   k = s⁺/(ε w⁺),

one equation in z = ln k:

    g(z) = ε e^z w⁺(z) − s⁺(z) = 0.

g is increasing wherever w⁺ ≥ 0 (F increases, M decreases in k), g(−∞) = −s < 0 and
g(+∞) = +∞, so it has a root; where w⁺ > 0 and s⁺ > 0 it is the only one (a root with w⁺ < 0
needs s⁺ = ε k w⁺ < 0, i.e. P F(k₀) > s, and then F(k₁) > F(k₀) forbids s⁺ > 0 at any larger
root k₁).  The root is bracketed (from the previous step's root when there is one, widening
fourfold) and refined by regula falsi with the Illinois rule to |Δz| ≤ :data:`Z_TOL`.  If the root
has s⁺ ≤ 0 or w⁺ ≤ 0, the required (s/P, w/Q) lies inside the law's rest set and the contact
sticks: s⁺ = w⁺ = 0 under the force and moment (s/P, w/Q) that stop it (the law has no limit at
v = ω = 0, the paper's conclusion 3).  Pure pivoting (s = 0: k = 0, F = 0, M = M(0)) and pure
sliding (w = 0: k = ∞, F = 1, M = 0) are one-line cases.

:func:`implicit_solve` is compiled by numba (through :mod:`contensou_sym.numeric`'s ``jit``) and
evaluates the exact law (1.3)/(1.5) (``numeric.friction``'s scalar kernel) or the Padé fits
(1.4)/(1.6); any other law object (``force(k)``, ``moment(k)``, e.g. ``numeric.law(tol)``) runs
the same code as Python (:func:`python_twin`).  No MuJoCo here.
"""

from __future__ import annotations

import math
import types
from typing import Any, Callable

from ..base.args import choice, real
from ..numeric._generated import force_pade_scalar, friction_scalar, moment_pade_scalar
from ..numeric._kernels import jit

__all__ = ["EXACT", "PADE", "Z_RANGE", "Z_TOL", "law_code", "law_values", "implicit_solve",
           "implicit_step", "python_law_values", "python_twin", "python_solver"]

#: law codes of the compiled kernels (any other law runs as Python, :func:`python_twin`)
EXACT, PADE = 0, 1
#: the range of z = ln k searched: F(e^-60) ≈ 1.1e-26, 1 − F(e^60) ≈ 1e-53, the ends of the law
Z_RANGE = (-60.0, 60.0)
#: the root's bracket in z = ln k is closed to this width (relative 1e-12 in k)
Z_TOL = 1e-12
_WARM = 1.0 / 64.0        # half-width of the first bracket around the previous step's root
_MAX_ITER = 200


def law_code(law: Any) -> int:
    """:data:`EXACT` for "exact", :data:`PADE` for "pade", -1 for an object with ``force(k)``
    and ``moment(k)``; ``ValueError`` naming ``law`` otherwise."""
    if isinstance(law, str):
        return (EXACT, PADE)[("exact", "pade").index(choice("law", law, ("exact", "pade")))]
    if not (callable(getattr(law, "force", None)) and callable(getattr(law, "moment", None))):
        raise ValueError(f"law must be 'exact', 'pade' or an object with force(k) and moment(k), got {law!r}")
    return -1


@jit
def law_values(code, k):
    """(F(k), M(k)): the exact law (1.3), (1.5) for ``code`` = EXACT, the fits (1.4), (1.6) for PADE."""
    if code == 1:
        return force_pade_scalar(k), moment_pade_scalar(k)
    return friction_scalar(k)


def python_law_values(law: Any) -> Callable[[int, float], tuple[float, float]]:
    """(code, k) → (F, M) of a law object, for :func:`python_twin` (the code is ignored)."""
    return lambda code, k: (float(law.force(k)), float(law.moment(k)))


def python_twin(kernel: Any, **names: Any) -> Callable:
    """The Python function of a compiled ``kernel`` (its ``py_func``, or itself without numba),
    with the global ``names`` rebound: the same code, run by Python (for a law that numba cannot
    call, ``law_values=python_law_values(law)``)."""
    fn = getattr(kernel, "py_func", kernel)
    return types.FunctionType(fn.__code__, {**fn.__globals__, **names}, fn.__name__,
                              fn.__defaults__, fn.__closure__)


def python_solver(law: Any) -> Callable:
    """:func:`implicit_solve` run as Python with the ``force(k)``, ``moment(k)`` of a law object."""
    values = python_law_values(law)
    return python_twin(implicit_solve, _g=python_twin(_g, law_values=values), law_values=values)


@jit
def _g(z, s, w, P, Q, eps, code):
    """g(z) = ε e^z (w − Q M(e^z)) − (s − P F(e^z)) (module docstring)."""
    k = math.exp(z)
    F, M = law_values(code, k)
    return eps * k * (w - Q * M) - (s - P * F)


@jit
def implicit_solve(s, w, P, Q, eps, code, z_guess):
    """End-of-step (s⁺, w⁺, F_eff, M_eff, ln k⁺) of the backward-Euler step (module docstring).

    s, w ≥ 0 slip speed and spin magnitude now; P, Q > 0 the velocity changes per unit F and M
    over the step; ``code`` the law (:func:`law_code`); ``z_guess`` the previous step's ln k⁺
    (NaN or ±inf: none).  F_eff = (s − s⁺)/P and M_eff = (w − w⁺)/Q are the dimensionless force
    and moment applied: F(k⁺), M(k⁺) while the contact slides, inside the rest set when it sticks.
    """
    if s <= 0.0 and w <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, -math.inf
    if s <= 0.0:                                    # pure pivot: k = 0, F = 0
        M0 = law_values(code, 0.0)[1]
        wp = max(w - Q * M0, 0.0)
        return 0.0, wp, 0.0, (w - wp) / Q, -math.inf
    if w <= 0.0:                                    # pure slide: k = ∞, F = 1, M = 0
        sp = max(s - P, 0.0)
        return sp, 0.0, (s - sp) / P, 0.0, math.inf
    zmin, zmax = Z_RANGE
    if zmin < z_guess < zmax:                       # bracket around the previous root, widening
        half = _WARM
        lo, hi = max(z_guess - half, zmin), min(z_guess + half, zmax)
        glo, ghi = _g(lo, s, w, P, Q, eps, code), _g(hi, s, w, P, Q, eps, code)
        while not (glo < 0.0 <= ghi) and (lo > zmin or hi < zmax):
            half *= 4.0
            if glo >= 0.0:
                hi, ghi = lo, glo
                lo = max(lo - half, zmin)
                glo = _g(lo, s, w, P, Q, eps, code)
            else:
                lo, glo = hi, ghi
                hi = min(hi + half, zmax)
                ghi = _g(hi, s, w, P, Q, eps, code)
    else:
        lo, hi = zmin, zmax
        glo, ghi = _g(lo, s, w, P, Q, eps, code), _g(hi, s, w, P, Q, eps, code)
    if glo >= 0.0:                                  # k⁺ below e^-60: the lower end
        zr = lo
    elif ghi < 0.0:                                 # k⁺ above e^60: the upper end
        zr = hi
    else:                                           # regula falsi, Illinois rule
        zr, side = hi, 0
        for _ in range(_MAX_ITER):
            zr = lo + (hi - lo) * (-glo) / (ghi - glo)
            if not lo < zr < hi:
                zr = 0.5 * (lo + hi)
            gr = _g(zr, s, w, P, Q, eps, code)
            if gr < 0.0:
                lo, glo = zr, gr
                if side == -1:
                    ghi *= 0.5
                side = -1
            else:
                hi, ghi = zr, gr
                if side == 1:
                    glo *= 0.5
                side = 1
            if gr == 0.0 or hi - lo <= Z_TOL:
                break
    F, M = law_values(code, math.exp(zr))
    sp, wp = s - P * F, w - Q * M
    if sp <= 0.0 or wp <= 0.0:                      # no root with both positive: the contact sticks
        return 0.0, 0.0, s / P, w / Q, zr
    return sp, wp, F, M, zr


def implicit_step(s: float, w: float, P: float, Q: float, eps: float, law: Any = "exact",
                  z_guess: float | None = None) -> tuple[float, float, float, float, float]:
    """End-of-step (s⁺, w⁺, F_eff, M_eff, ln k⁺) of the backward-Euler friction step
    (:func:`implicit_solve`, module docstring); ``law`` "exact", "pade" or an object with
    ``force(k)`` and ``moment(k)``; ``z_guess`` the previous step's ln k⁺ (None: search all of
    :data:`Z_RANGE`)."""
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
