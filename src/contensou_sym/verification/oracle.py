"""The oracle of the float64 kernels: the derived closed forms at high precision, the ulp error
against them, the sample points, and the accuracy each kernel promises (one place).

:func:`reference` evaluates the derived closed form of :mod:`contensou_sym.contact` in mpmath with
guard digits growing with k (40 + 4·log10 k + 20: the k > 1 branch loses about 4·log10 k digits
to cancellation), and for k ≥ 1e8 its series in 1/k (``sympy.series``, 14 orders) at 60 digits;
k = ∞ takes the exact limits.  None of the generated code is used.  The tests, ``verify`` and the
benchmarks read their tolerances from :data:`ULP_BOUND` (as scipy.special's FuncData tables do).
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Callable

import mpmath as mp
import numpy as np
import sympy as sp

from ..derive import closed_forms, contact
from ..derive.symbols import k as K
from ..derive.symbols import w_inf as _s

__all__ = ["QUANTITIES", "LIMITS", "ULP_BOUND", "reference", "references", "ulp_error", "sample_points",
           "series_at_infinity"]

#: The accuracy each float64 kernel promises, in ulps of the correctly rounded value (of the
#: subnormal grid where that is subnormal), over every float k ≥ 0 and inf; the Hertz law
#: ``numeric.force`` …, the fits ``numeric.force_pade`` …, the uniform-pressure law
#: ``numeric.force(k, pressure="uniform")`` ….
ULP_BOUND = {
    **{name: 3.0 for name in ("force", "moment", "moment_about_ic", "friction")},
    **{name: 3.0 for name in ("force_pade", "moment_pade")},
    **{f"uniform.{name}": 3.0 for name in ("force", "moment", "moment_about_ic", "friction")},
}


QUANTITIES = ("force", "moment", "moment_about_ic")
LIMITS = {"force": mp.mpf(1), "moment": mp.mpf(0), "moment_about_ic": mp.inf}


@lru_cache(maxsize=None)
def series_at_infinity(name: str) -> Callable:
    """The k > 1 branch of ``name`` as its series in s = 1/k to O(s^14), an mpmath function of s.

    >>> mp.nstr(series_at_infinity("force")(mp.mpf(1) / 1000), 17)     # 1 − 1/(10k²) − 3/(280k⁴) …
    '0.99999989999998928'
    """
    _, outer = contact.branches(name)
    e_s = outer.subs(K, 1 / _s).subs(sp.sqrt(-1 + _s**-2), sp.sqrt(1 - _s**2) / _s)
    return sp.lambdify(_s, sp.series(e_s, _s, 0, 14).removeO(), "mpmath")


def reference(name: str, k: float) -> mp.mpf:
    """The derived closed form of ``name`` at float k, correct to ≥ 40 digits.

    >>> mp.nstr(reference("force", 2.0), 20), mp.nstr(reference("moment", 1e10), 20)
    ('0.97427857925749347761', '2.0e-11')
    >>> reference("moment_about_ic", float("inf"))
    mpf('+inf')
    """
    if math.isinf(k):
        return LIMITS[name]
    if k < 1e8:
        return closed_forms.law_value(name, k, 50)
    with mp.workdps(60):  # the omitted terms of the series at ∞ are O(k^-14) relative
        return +series_at_infinity(name)(1 / mp.mpf(k))


def references(name: str, ks: np.ndarray) -> list[mp.mpf]:
    """:func:`reference` at each float of ``ks``.

    >>> [mp.nstr(x, 15) for x in references("moment", np.array([0.0, 1.0]))]      # 3π/16, 9π/128
    ['0.589048622548086', '0.220893233455532']
    """
    return [reference(name, float(x)) for x in ks]


def ulp_error(values: np.ndarray, refs: list[mp.mpf]) -> np.ndarray:
    """|value − ref| in units of the last place of float(ref) (inf where one is not finite
    and they differ, e.g. a nan or ±inf from a method that breaks down).

    >>> with mp.workdps(30):
    ...     refs = [mp.mpf(1) / 10, mp.mpf(3) / 10]
    >>> ulp_error(np.array([0.1, 0.1 + 0.2]), refs)
    array([0.4, 0.8])
    >>> ulp_error(np.array([np.nan, np.inf]), [mp.mpf(1), mp.inf])
    array([inf,  0.])
    """
    out = np.empty(len(refs))
    with mp.workdps(60):
        for i, (v, r) in enumerate(zip(values, refs)):
            v = float(v)
            if mp.isinf(r) or math.isinf(v) or math.isnan(v):
                out[i] = 0.0 if (mp.isinf(r) and v == float(r)) else math.inf
                continue
            rf = float(r)
            # divided in mpmath: |v − r| of a subnormal r is itself below the float grid
            out[i] = float(abs(mp.mpf(v) - r) / math.ulp(rf)) if rf != 0 else (0.0 if v == 0 else math.inf)
    return out


def sample_points(n: int, seed: int = 0) -> np.ndarray:
    """Test points: log-uniform over [1e-300, 1e300], dense on both sides of k = 1 (1e-12..1e-2),
    log-uniform [1e-3, 1e3], subnormals, 0, inf, and every branch threshold ± a few ulp.

    The same points on every machine: each is m·2^e with m uniform in [1, 2) and e a uniform
    integer (``np.ldexp``, exact), never a libm's ``10 ** x``.

    >>> p = sample_points(100)
    >>> float(p.min()), bool(np.isinf(p).any()), bool(np.any((p > 1) & (p < 1 + 1e-11)))
    (0.0, True, True)
    """
    from ..numeric import _generated as g

    rng = np.random.default_rng(seed)
    m = max(n // 5, 1)

    def binades(lo: int, hi: int) -> np.ndarray:   # 2^lo ≤ x < 2^hi, uniform in the exponent
        return np.ldexp(rng.uniform(1.0, 2.0, m), rng.integers(lo, hi, m))

    parts = [
        binades(-997, 997),        # 1e-300 … 1e300
        binades(-10, 10),          # 1e-3 … 1e3
        1 + binades(-40, -7),      # 1 + 1e-12 … 1 + 1e-2
        1 - binades(-40, -7),
        binades(0, 7),             # 1 … 100
        np.array([0.0, 5e-324, 1e-310, 2.2250738585072014e-308, 1e-200, 1.0, np.inf, 1e300]),
    ]
    edges = set()
    for nm in ("BOUNDS_FORCE", "BOUNDS_MOMENT", "BOUNDS_MOMENT_ABOUT_IC"):
        edges |= set(getattr(g, f"_{nm}").tolist())
    for e in sorted(edges):
        lo, hi = [e], [e]
        for _ in range(4):
            lo.append(np.nextafter(lo[-1], 0))
            hi.append(np.nextafter(hi[-1], np.inf))
        parts.append(np.array(lo + hi[1:]))
    return np.concatenate(parts)
