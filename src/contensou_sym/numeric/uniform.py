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
    """Σ_j coeffs[j] z^j by Horner's scheme."""
    out = np.zeros_like(z)
    for c in reversed(coeffs):
        out = out * z + c
    return out


def _evaluate(fname: str, nout: int, k: Any, out: Any = None) -> list:
    return evaluate(k, getattr(_g, f"{fname}_array"), nout, getattr(_g, f"{fname}_loop"), out)


def force(k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
    """F/(Nf) under uniform pressure; k ≥ 0 (inf: 1)."""
    return _evaluate("force", 1, k, out)[0]


def moment(k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
    """M/(Nfε) about the contact centre under uniform pressure; k ≥ 0 (inf: 0)."""
    return _evaluate("moment", 1, k, out)[0]


def moment_about_ic(k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
    """M_h/(Nfε) about the instantaneous centre under uniform pressure; k ≥ 0 (inf: inf)."""
    return _evaluate("moment_about_ic", 1, k, out)[0]


def friction(k: Any, *, out: tuple | None = None) -> tuple[np.ndarray | np.float64, np.ndarray | np.float64]:
    """(F, M) under uniform pressure (one m₁ and one ln m₁ for both)."""
    F, M = _evaluate("friction", 2, k, out)
    return F, M
