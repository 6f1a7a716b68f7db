"""τ* by mpmath quadrature of the exact identity of :mod:`.asymptotics` (no expansion used).

The independent check of the small-μ expansions: the rates of (2.6) for the Padé law
(:func:`.similarity.planar_rates`) or the exact law ((1.3)/(1.5) with the constants of
:func:`.asymptotics.law_form`) integrated along the orbit in x = ln(k/k_0).
"""

from __future__ import annotations

from functools import lru_cache
from typing import Callable

import mpmath
import sympy as sp

from ..base.args import choice, dps as _dps, mp_real
from . import closed_forms, similarity
from .asymptotics import LAWS, law_form
from .quadrature import gauss_legendre, panels
from .symbols import mu, up, v

__all__ = ["reference_stop_time"]


def reference_stop_time(mu_: object, u0: object, v0: object, dps: int = 30,
                        law: str = "pade") -> mpmath.mpf:
    """τ* by mpmath quadrature of the exact identity, from the raw rates (no expansion used).

    The rates of (2.6) at u = 1, v = μk (:func:`similarity.planar_rates` for the Padé law; the
    closed forms of :func:`contact.force`, :func:`contact.moment` with the constants of
    :func:`law_form` for ``law="exact"``) give G(k) = d ln u/dp = v u̇/(u v̇) and
    D(k) = −dτ/dp/u = −v/(u v̇); then, with β = G(0)/(1 − G(0)) and x = ln(k/k_0),

        τ*/u_0 = Ω(0)/β + ∫_{−∞}^0 e^{βx} (Ω(k) − Ω(0)) dx,   Ω = e^{ℓ̃} D/(1 − G),
        ℓ̃(x) = −∫_x^0 [G/(1 − G) − β] dx'.

    Both integrands are analytic in x except where the law has a break (k = 1 for the exact law,
    where the panels are graded geometrically), so composite Gauss–Legendre panels (width ≤ 1 in x,
    ``n`` nodes) are used, ℓ̃ accumulated panel by panel from x = 0 and, inside a panel, integrated
    from the panel's right end to each node with its own Gauss–Legendre rule.  The integrand
    Ω − Ω(0) = O(k), so the range is cut where k < 10^−(dps+5).

    >>> mpmath.nstr(reference_stop_time(0.1, 1, 1, dps=20), 12)       # = similarity.stop_time at μ = 1/10
    '33.5801868286'
    >>> reference_stop_time(0.1, 0, 0)
    Traceback (most recent call last):
        ...
    ValueError: u0 and v0 must not both be 0 (no motion: v = ω = 0)
    """
    law, dps = choice("law", law, LAWS), _dps(dps)
    rates = _mp_rates(law)
    with mpmath.workdps(dps + 10):
        m_ = mp_real("mu", mu_, positive=True, maximum=1)
        U0, V0 = mp_real("u0", u0, nonnegative=True), mp_real("v0", v0, nonnegative=True)
        if U0 == 0 and V0 == 0:
            raise ValueError("u0 and v0 must not both be 0 (no motion: v = ω = 0)")
        if U0 == 0:
            _, dv = rates(m_, mpmath.mpf(0), mpmath.mpf(1))
            return +(-V0 / dv)
        K0 = V0 / (m_ * U0)

        def GD(kk):
            du, dv = rates(m_, mpmath.mpf(1), m_ * kk)
            return m_ * kk * du / dv, -m_ * kk / dv

        tiny = mpmath.mpf(10) ** (-(2 * dps + 20))
        G0, D0 = GD(tiny)
        beta_ = G0 / (1 - G0)

        def ker(x):
            g, _ = GD(K0 * mpmath.exp(x))
            return g / (1 - g) - beta_

        n = max(12, dps // 2 + 6)
        xg, wg = gauss_legendre(n)
        # ℓ̃(−∞) → Ω(0): integrate ker over the whole range first
        x_min = mpmath.log(mpmath.mpf(10) ** (-(dps + 5)) / max(K0, 1)) - 5
        pieces = panels(x_min, mpmath.mpf(0), [mpmath.log(1 / K0)] if law == "exact" else [])
        ell_at = [mpmath.mpf(0)]  # ℓ̃ at the panel left ends, from the right (x = 0) leftwards
        for a, b in reversed(pieces):
            h = (b - a) / 2
            ell_at.append(ell_at[-1] - h * mpmath.fsum(w * ker(a + h * (t + 1)) for t, w in zip(xg, wg)))
        ell_left = list(reversed(ell_at[1:]))  # ℓ̃(a) for each panel, in panel order
        ell_right = ell_left[1:] + [mpmath.mpf(0)]
        Om0 = mpmath.exp(ell_left[0]) * D0 / (1 - G0)  # ℓ̃ beyond x_min is O(k_min): negligible
        if V0 == 0 or K0 == 0:
            return +(U0 * Om0 / beta_)
        total = mpmath.mpf(0)
        for (a, b), er in zip(pieces, ell_right):
            h = (b - a) / 2
            for t, w in zip(xg, wg):
                x = a + h * (t + 1)
                hh = (b - x) / 2  # ℓ̃(x) = ℓ̃(b) − ∫_x^b ker
                ell_x = er - hh * mpmath.fsum(w2 * ker(x + hh * (t2 + 1)) for t2, w2 in zip(xg, wg))
                g, d = GD(K0 * mpmath.exp(x))
                total += h * w * mpmath.exp(beta_ * x) * (mpmath.exp(ell_x) * d / (1 - g) - Om0)
        return +(U0 * (Om0 / beta_ + total))


@lru_cache(maxsize=None)
def _mp_rates(law: str) -> Callable:
    du, dv = similarity.planar_rates()
    if law == "exact":
        lf = law_form()
        cv_f, cu_f = sp.lambdify([], lf["c_v"], "mpmath"), sp.lambdify([], lf["c_u"], "mpmath")

        def rates(m_, uu, vv):
            # constants evaluated at the caller's working precision, the law with its guard digits
            kv = vv / (m_ * uu)
            dps = mpmath.mp.dps
            return (m_ * cu_f() * closed_forms.law_value("moment", kv, dps),
                    cv_f() * closed_forms.law_value("force", kv, dps))

        return rates
    f = sp.lambdify((mu, up, v), (du, dv), "mpmath")
    return lambda m_, uu, vv: f(m_, uu, vv)
