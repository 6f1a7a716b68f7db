"""The friction law in float64: thin wrappers around the generated kernels.

Dimensionless, k = h/ε = v/(ε|ω|) ≥ 0 (``inf`` allowed: pure sliding):

* :func:`force`            F/(Nf), eq. (1.3)
* :func:`moment`           M/(Nfε) about the contact centre, eq. (1.5)
* :func:`moment_about_ic`  M_h/(Nfε) about the instantaneous centre (= M + kF)
* :func:`friction`         (F, M) together, sharing the common work
* :func:`force_pade`, :func:`moment_pade`   the fits (1.4) and (1.6)

and the dimensional law :func:`contact_friction`.  The code is generated from the derivation by
``contensou-sym regenerate`` (:mod:`contensou_sym.codegen`); it is compiled by numba when that is
installed (set ``CONTENSOU_SYM_NO_NUMBA=1`` for the pure-NumPy path, same formulas).
"""

from __future__ import annotations

from functools import lru_cache
from types import ModuleType
from typing import Any

import numpy as np

from ._validate import as_float_array, broadcast, restore

__all__ = ["force", "moment", "moment_about_ic", "friction", "force_pade", "moment_pade",
           "contact_friction", "backend"]


@lru_cache(maxsize=None)
def _gen() -> ModuleType:
    """The generated module, imported on first use (this is when numba is imported, if at all)."""
    from . import _generated

    return _generated


def backend() -> str:
    """``"numba"`` or ``"numpy"``: which path evaluates the law in this process."""
    from ._kernels import BACKEND

    return BACKEND


def _evaluate(fname: str, nout: int, k: Any) -> tuple[np.ndarray, ...]:
    kk = as_float_array("k", k, check_values=False)
    flat = np.ascontiguousarray(kk).reshape(-1)
    g = _gen()
    if backend() == "numba":
        outs = tuple(np.empty_like(flat) for _ in range(nout))
        if getattr(g, f"{fname}_loop")(flat, *outs):  # count of k that are not >= 0
            as_float_array("k", kk, nonnegative=True)  # raises the ValueError that says why
    else:
        as_float_array("k", kk, nonnegative=True)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            outs = getattr(g, f"{fname}_array")(flat)
        outs = tuple(np.broadcast_to(np.asarray(o, dtype=np.float64), flat.shape).copy() for o in outs)
    return tuple(restore(o.reshape(kk.shape), kk) for o in outs)


def force(k: Any) -> np.ndarray | np.float64:
    """F/(Nf), eq. (1.3): (3π/32) k (4 − k²) for k ≤ 1; for k > 1
    (3k/16 + 3/(8k)) sqrt(k² − 1) + (3k/4 − 3k³/16) asin(1/k); F(∞) = 1.  A few ulp."""
    return _evaluate("force", 1, k)[0]


def moment(k: Any) -> np.ndarray | np.float64:
    """M/(Nfε) about the contact centre, eq. (1.5): (3π/128)(3k⁴ − 8k² + 8) for k ≤ 1; for k > 1
    (9/32 − 9k²/64) sqrt(k² − 1) + (9k⁴/64 − 3k²/8 + 3/8) asin(1/k); M ~ 1/(5k), M(∞) = 0."""
    return _evaluate("moment", 1, k)[0]


def moment_about_ic(k: Any) -> np.ndarray | np.float64:
    """M_h/(Nfε) about the instantaneous centre of velocities, = M + kF:
    (3π/128)(8 + 8k² − k⁴) for k ≤ 1; (21/32 + 3k²/64) sqrt(k² − 1)
    + (3/8 + 3k²/8 − 3k⁴/64) asin(1/k) for k > 1; M_h ~ k, M_h(∞) = ∞."""
    return _evaluate("moment_about_ic", 1, k)[0]


def friction(k: Any) -> tuple[np.ndarray | np.float64, np.ndarray | np.float64]:
    """(F/(Nf), M/(Nfε)), eqs. (1.3) and (1.5), computed together (one pass, shared work)."""
    F, M = _evaluate("friction", 2, k)
    return F, M


def force_pade(k: Any) -> np.ndarray | np.float64:
    """Eq. (1.4): F/(Nf) ≈ 3πk/(8 + 3πk)."""
    return _evaluate("force_pade", 1, k)[0]


def moment_pade(k: Any) -> np.ndarray | np.float64:
    """Eq. (1.6): M/(Nfε) ≈ 3π/(16 + 15πk)."""
    return _evaluate("moment_pade", 1, k)[0]


AT_REST = ("raise", "zero", "nan")


def contact_friction(v: Any, omega: Any, eps: Any, N: Any, f: Any, *, at_rest: str = "raise",
                     law: str = "exact") -> tuple[np.ndarray, np.ndarray | np.float64]:
    """Friction force vector and pivoting moment of a sliding and spinning Hertz contact.

    ``v`` is the slip velocity of the contact centre, shape (..., 2); ``omega`` the spin (sign
    gives the sense), ``eps`` > 0 the contact radius, ``N`` ≥ 0 the normal load, ``f`` ≥ 0 the
    friction coefficient; all broadcast against ``v[..., 0]``.  With k = |v|/(ε|ω|):

        force  = −N f F̂(k) v/|v|          (opposite the slip; eq. 1.3)
        moment = −N f ε M̂(k) sign(ω)      (opposite the spin; eq. 1.5)

    Pure sliding (ω = 0, k = ∞) gives −N f v/|v| and no moment; pure pivoting (v = 0, k = 0)
    gives no force and −(3π/16) N f ε sign(ω).  At v = ω = 0 the law has no limit (the paper's
    conclusion 3): ``at_rest="raise"`` (default) raises ``ValueError``; ``"zero"`` returns zero
    force and moment there (a body at rest); ``"nan"`` returns NaN there.  ``law="pade"`` uses
    the fits (1.4), (1.6) instead of the exact law.
    """
    if at_rest not in AT_REST:
        raise ValueError(f"at_rest must be one of {AT_REST}, got {at_rest!r}")
    if law not in ("exact", "pade"):
        raise ValueError(f"law must be 'exact' or 'pade', got {law!r}")
    vv = as_float_array("v", v, allow_inf=False, last_dim=2)
    w = as_float_array("omega", omega, allow_inf=False)
    e = as_float_array("eps", eps, positive=True, allow_inf=False)
    NN = as_float_array("N", N, nonnegative=True, allow_inf=False)
    ff = as_float_array("f", f, nonnegative=True, allow_inf=False)
    speed = np.hypot(vv[..., 0], vv[..., 1])
    speed, w, e, NN, ff = broadcast(v=speed, omega=w, eps=e, N=NN, f=ff)
    rest = (speed == 0) & (w == 0)
    if rest.any() and at_rest == "raise":
        raise ValueError("v = 0 and omega = 0: the friction law has no limit at rest "
                         "(pass at_rest='zero' or 'nan' to choose a value)")
    with np.errstate(divide="ignore", invalid="ignore"):
        k = np.where(rest, 0.0, speed / (e * np.abs(w)))
        k = np.where(np.isnan(k), np.inf, k)  # |v| = inf is rejected above; 0/0 only at rest
        if law == "exact":
            F, M = friction(k)
        else:
            F, M = force_pade(k), moment_pade(k)
        unit = np.where(speed[..., None] > 0, vv / np.where(speed > 0, speed, 1.0)[..., None], 0.0)
    fvec = -(NN * ff * F)[..., None] * unit
    mom = -NN * ff * e * M * np.sign(w)
    if rest.any():
        fill = 0.0 if at_rest == "zero" else np.nan
        fvec = np.where(rest[..., None], fill, fvec)
        mom = np.where(rest, fill, mom)
    if mom.ndim == 0:
        mom = np.float64(mom)
    return fvec, mom
