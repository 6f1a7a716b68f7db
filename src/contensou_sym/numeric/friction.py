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

from ..base.args import choice
from ..base.args import pressure as pressure_name
from . import uniform
from ._sphere_generated import F_SLOPE_AT_ZERO
from ._kernels import evaluate
from ._validate import as_float_array, broadcast

def _uniform(pressure: Any) -> bool:
    """True for ``pressure="uniform"`` (numeric/uniform.py), False for "hertz"; ValueError otherwise."""
    return pressure_name(pressure) == "uniform"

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


def _evaluate(fname: str, nout: int, k: Any) -> list:
    g = _gen()
    return evaluate(k, getattr(g, f"{fname}_array"), nout, getattr(g, f"{fname}_loop"))


def force(k: Any, pressure: str = "hertz") -> np.ndarray | np.float64:
    """F/(Nf), eq. (1.3): (3π/32) k (4 − k²) for k ≤ 1; for k > 1
    (3k/16 + 3/(8k)) sqrt(k² − 1) + (3k/4 − 3k³/16) asin(1/k); F(∞) = 1.  A few ulp.
    ``pressure="uniform"``: the flat-punch law of :mod:`numeric.uniform`."""
    if _uniform(pressure):
        return uniform.force(k)
    return _evaluate("force", 1, k)[0]


def moment(k: Any, pressure: str = "hertz") -> np.ndarray | np.float64:
    """M/(Nfε) about the contact centre, eq. (1.5): (3π/128)(3k⁴ − 8k² + 8) for k ≤ 1; for k > 1
    (9/32 − 9k²/64) sqrt(k² − 1) + (9k⁴/64 − 3k²/8 + 3/8) asin(1/k); M ~ 1/(5k), M(∞) = 0.
    ``pressure="uniform"``: the flat-punch law of :mod:`numeric.uniform`."""
    if _uniform(pressure):
        return uniform.moment(k)
    return _evaluate("moment", 1, k)[0]


def moment_about_ic(k: Any, pressure: str = "hertz") -> np.ndarray | np.float64:
    """M_h/(Nfε) about the instantaneous centre of velocities, = M + kF:
    (3π/128)(8 + 8k² − k⁴) for k ≤ 1; (21/32 + 3k²/64) sqrt(k² − 1)
    + (3/8 + 3k²/8 − 3k⁴/64) asin(1/k) for k > 1; M_h ~ k, M_h(∞) = ∞.
    ``pressure="uniform"``: the flat-punch law of :mod:`numeric.uniform`."""
    if _uniform(pressure):
        return uniform.moment_about_ic(k)
    return _evaluate("moment_about_ic", 1, k)[0]


def friction(k: Any, pressure: str = "hertz") -> tuple[np.ndarray | np.float64, np.ndarray | np.float64]:
    """(F/(Nf), M/(Nfε)), eqs. (1.3) and (1.5), computed together (one pass, shared work)."""
    if _uniform(pressure):
        return uniform.friction(k)
    F, M = _evaluate("friction", 2, k)
    return F, M


def force_pade(k: Any) -> np.ndarray | np.float64:
    """Eq. (1.4): F/(Nf) ≈ 3πk/(8 + 3πk)."""
    return _evaluate("force_pade", 1, k)[0]


def moment_pade(k: Any) -> np.ndarray | np.float64:
    """Eq. (1.6): M/(Nfε) ≈ 3π/(16 + 15πk)."""
    return _evaluate("moment_pade", 1, k)[0]


AT_REST = ("raise", "zero", "nan")
_K_ASYMPTOTIC = 2.0**64  # beyond it (and below its inverse) contact_friction uses the leading terms
_F1 = F_SLOPE_AT_ZERO  # F ~ (3π/8) k as k → 0, both laws (generated)


def _ratio(nums: tuple, dens: tuple) -> np.ndarray:
    """Π nums / Π dens for non-negative finite arrays (dens > 0), with mantissas and exponents
    apart (np.frexp) so that no intermediate overflows or underflows; one np.ldexp at the end
    (inf only if the result itself exceeds the largest float)."""
    m, ex = np.float64(1.0), 0
    for a in nums:
        ma, ea = np.frexp(a)
        m, ex = m * ma, ex + ea
    for b in dens:
        mb, eb = np.frexp(b)
        m, ex = m / mb, ex - eb
    return np.ldexp(m, ex)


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
    the fits (1.4), (1.6) instead of the exact law.  Any finite inputs: |v|, k and the products
    are formed without intermediate overflow or underflow, so a result that is a float is
    returned as one (e.g. the moment ε²|ω|N f/(5|v|) when k overflows).
    """
    choice("at_rest", at_rest, AT_REST)
    choice("law", law, ("exact", "pade"))
    vv = as_float_array("v", v, allow_inf=False, last_dim=2)
    w = as_float_array("omega", omega, allow_inf=False)
    e = as_float_array("eps", eps, positive=True, allow_inf=False)
    NN = as_float_array("N", N, nonnegative=True, allow_inf=False)
    ff = as_float_array("f", f, nonnegative=True, allow_inf=False)
    # |v| = scale·h with h = |v/scale| in [1, √2] (no overflow of |v|; a component that
    # underflows in v/scale changes h by less than 2^-1074)
    scale = np.maximum(np.abs(vv[..., 0]), np.abs(vv[..., 1]))
    h = np.hypot(*np.moveaxis(vv / np.where(scale > 0, scale, 1.0)[..., None], -1, 0))
    scale, w, e, NN, ff = broadcast(v=scale, omega=w, eps=e, N=NN, f=ff)
    h = np.broadcast_to(h, scale.shape)
    vx, vy = (np.broadcast_to(vv[..., i], scale.shape) for i in (0, 1))
    rest = (scale == 0) & (w == 0)
    if rest.any() and at_rest == "raise":
        raise ValueError("v = 0 and omega = 0: the friction law has no limit at rest "
                         "(pass at_rest='zero' or 'nan' to choose a value)")
    spin = np.abs(w)
    spinning = spin > 0
    with np.errstate(over="ignore"):  # k beyond the largest float is inf: sliding, F = 1, below
        k = _ratio((scale, h), (e, np.where(spinning, spin, 1.0)))
    k = np.where(rest, 0.0, np.where(spinning, k, np.inf))
    if law == "exact":
        F, M = friction(k)
    else:
        F, M = force_pade(k), moment_pade(k)
    # the products without intermediate overflow or underflow (_ratio), the force componentwise,
    # force_i = N f F v_i/|v|; for k ≤ 2^-64 from F = (3π/8) k, force_i = (3π/8) N f v_i/(ε|ω|),
    # for k ≥ 2^64 the moment from M = 1/(5k), ε M = ε²|ω|/(5|v|) (no k, which may overflow, and
    # no subnormal M); both laws have these leading terms, with relative corrections below 2^-63
    # there.  Where a form is not used its inputs are 0 (numerators) and 1 (denominators).
    far, near = k >= _K_ASYMPTOTIC, k <= 1 / _K_ASYMPTOTIC
    moving = scale > 0
    one = np.float64(1.0)

    def component(c: np.ndarray) -> np.ndarray:
        a = np.abs(c)
        lead = _ratio((NN, ff, _F1, np.where(near, a, 0.0)), (e, np.where(near & spinning, spin, one)))
        full = _ratio((NN, ff, F, np.where(near, 0.0, a)), (np.where(moving, scale, one), np.where(moving, h, one)))
        return -np.sign(c) * np.where(near, lead, full)

    fvec = np.stack([component(vx), component(vy)], axis=-1)
    mmag = np.where(far, _ratio((NN, ff, e, e, np.where(far, spin, 0.0)),
                                (5.0, np.where(far, scale, one), np.where(far, h, one))),
                    _ratio((NN, ff, e, M), ()))
    mom = -mmag * np.sign(w)
    if rest.any():
        fill = 0.0 if at_rest == "zero" else np.nan
        fvec = np.where(rest[..., None], fill, fvec)
        mom = np.where(rest, fill, mom)
    if mom.ndim == 0:
        mom = np.float64(mom)
    return fvec, mom
