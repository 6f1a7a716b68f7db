"""The uniform-pressure law in float64: thin wrappers around the generated kernels.

F(k), M(k), M_h(k) of a flat circular contact under uniform pressure (``contact.force(pressure=
"uniform")`` …), evaluated by ``_uniform_generated.py`` (:mod:`contensou_sym.generate.uniform_kernels`):
with m₁ = 1 − m (m = k² on k ≤ 1, 1/k² on k > 1, formed without cancellation),

    q = w(k)·[R(m₁ − ½) − ln(m₁)·m₁·T₁(m₁ − ½)],

w ∈ {1, k, 1/k}, R and T₁ minimax polynomials on all of m₁ ∈ [0, 1] (the logarithm of K and E at
k = 1 is the term ln m₁), ln by a straight-line program (no libm).  No series pieces, no
double-double, no AGM: one branch-free program for every k ≥ 0.  Compiled by numba when it is
installed; ``CONTENSOU_SYM_NO_NUMBA=1`` runs the NumPy twins (the same operations, the same numbers
bit for bit).  Accuracy: the table in the generated file's header (≤ 3 ulp, bound and measured).

The disk (:mod:`.disk`) reads the series in k² and 1/k² of the same module (:data:`SMALL_K`,
:data:`LARGE_K`, :func:`horner`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _uniform_generated as _g
from ._kernels import evaluate

__all__ = ["force", "moment", "moment_about_ic", "friction", "horner", "SMALL_K", "LARGE_K"]

SMALL_K, LARGE_K = _g.SMALL_K, _g.LARGE_K


def horner(coeffs: tuple, z: np.ndarray) -> np.ndarray:
    """Σ_j coeffs[j] z^j by Horner's scheme.

    >>> horner((1.0, 2.0, 3.0), np.array([0.0, 1.0, 2.0]))        # 1 + 2z + 3z²
    array([ 1.,  6., 17.])

    The series F/k = 1 − k²/8 − k⁴/64 − … of the force at k = 1/2 (the disk's, :data:`SMALL_K`):

    >>> _g.FORCE_SMALL[:3]
    (1.0, -0.125, -0.015625)
    >>> bool(np.isclose(0.5 * horner(_g.FORCE_SMALL, np.float64(0.25)), force(0.5), rtol=1e-15, atol=0))
    True
    """
    out = np.zeros_like(z)
    for c in reversed(coeffs):
        out = out * z + c
    return out


def _evaluate(fname: str, nout: int, k: Any, out: Any = None) -> list:
    return evaluate(k, getattr(_g, f"{fname}_array"), nout, getattr(_g, f"{fname}_loop"), out)


def force(k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
    """F/(Nf) under uniform pressure; k ≥ 0 (inf: 1).

    F(0) = 0, F ~ k as k → 0, F(1) = 8/(3π) (to within 2^−52 relative, mpmath), F(∞) = 1, and
    the symmetry F(k) = k F(1/k) of the flat punch (F(2) = 2F(1/2)):

    >>> print(force(0.0), force(1e-20) / 1e-20, force(1.0), force(np.inf))
    0.0 1.0 0.8488263631567752 1.0
    >>> import mpmath
    >>> with mpmath.workdps(30):
    ...     print(abs(force(1.0) - 8 / (3 * mpmath.pi)) / (8 / (3 * mpmath.pi)) < 2.0**-52)
    True
    >>> k = np.array([0.3, 0.5, 2.0, 3.0])
    >>> force(k)
    array([0.29658592, 0.48384376, 0.96768751, 0.98591117])
    >>> np.allclose(force(k), k * force(1 / k), rtol=1e-15, atol=0)
    True
    >>> out = np.empty(4)
    >>> force(k, out=out) is out
    True
    >>> force([1.0, np.nan])
    Traceback (most recent call last):
        ...
    ValueError: k must not be NaN
    """
    return _evaluate("force", 1, k, out)[0]


def moment(k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
    """M/(Nfε) about the contact centre under uniform pressure; k ≥ 0 (inf: 0).

    M(0) = 2/3, M(1) = 8/(9π) (within 2^−52 relative, mpmath), M(∞) = 0 with kM → 1/4 (the
    Hertz law's limit is 1/5):

    >>> print(moment(0.0), moment(1.0), moment(np.inf), 1e8 * moment(1e8))
    0.6666666666666666 0.28294212105225836 0.0 0.25
    >>> import mpmath
    >>> with mpmath.workdps(30):
    ...     print(abs(moment(1.0) - 8 / (9 * mpmath.pi)) / (8 / (9 * mpmath.pi)) < 2.0**-52)
    True
    """
    return _evaluate("moment", 1, k, out)[0]


def moment_about_ic(k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
    """M_h/(Nfε) about the instantaneous centre under uniform pressure; k ≥ 0 (inf: inf).

    M_h = M + kF: 2/3 at k = 0, 32/(9π) at k = 1, ∞ at k = ∞:

    >>> print(moment_about_ic(0.0), moment_about_ic(1.0), moment_about_ic(np.inf))
    0.6666666666666666 1.1317684842090334 inf
    >>> k = np.array([0.5, 1.0, 2.0, 10.0])
    >>> np.allclose(moment_about_ic(k), moment(k) + k * force(k), rtol=1e-15, atol=0)
    True
    """
    return _evaluate("moment_about_ic", 1, k, out)[0]


def friction(k: Any, *, out: tuple | None = None) -> tuple[np.ndarray | np.float64, np.ndarray | np.float64]:
    """(F, M) under uniform pressure (one m₁ and one ln m₁ for both); ``out=(F_out, M_out)`` as in
    :func:`contensou_sym.numeric.hertz.friction`.  The numbers of :func:`force` and :func:`moment`:

    >>> k = np.array([0.0, 0.5, 1.0, 2.0, np.inf])
    >>> F, M = friction(k)
    >>> M
    array([0.66666667, 0.54774835, 0.28294212, 0.1278092 , 0.        ])
    >>> np.array_equal(F, force(k)), np.array_equal(M, moment(k))
    (True, True)
    >>> out = (np.empty(5), np.empty(5))
    >>> [a is b for a, b in zip(friction(k, out=out), out)]
    [True, True]
    >>> friction(k, out=(np.empty(5), np.empty(3)))
    Traceback (most recent call last):
        ...
    ValueError: out must have the shape of the result (5,), got (3,)
    """
    F, M = _evaluate("friction", 2, k, out)
    return F, M
