"""Checks of the small-μ asymptotics (the paper's closing paragraph).

Each check pairs a symbolic result of :mod:`contensou_sym.asymptotics` with a numeric
confirmation against an exact value that does not use the expansion (the ₂F₁ slip time of
:mod:`similarity`, the quadrature of the raw rates, mpmath at 50–60 digits).
"""

from __future__ import annotations

import math

import mpmath as mp
import sympy as sp

from ...derive import asymptotics as A
from ...derive.slip_time_quadrature import reference_stop_time
from ...generate import codegen
from ...derive import similarity as S
from ...derive.symbols import mu, u_0, v_0
from ..verdicts import Number, note
from ..verify import check, passed

_EQ = "section 2, small mu"


def _lambdas():
    exact = sp.lambdify((mu, u_0, v_0), S.stop_time(), "mpmath")
    orders = {n: sp.lambdify((mu, u_0, v_0), A.stop_time_asymptotic(n), "mpmath") for n in (0, 1, 2)}
    return exact, orders


@check("tau* expansion: matched expansion = expansion of the exact 2F1", _EQ)
def matched_equals_exact():
    c = A.stop_time_coefficients()  # raises DerivationError if the two routes differ
    lem = all(sp.simplify(r) == 0 for r in A.dilog_lemmas().values())
    detail = note("$tau_star/u_0 = 16/(5*mu) + mu*(3*pi*k_0/7 + (24/35)*log(1 + Z_0)) + mu**3*c_3(Z_0) + O(mu**5)$, "
                  "$c_3$ = ", sp.factor(c[3]), "; both routes, harmonic-sum lemmas proved")
    return passed(c[-1] == sp.Rational(16, 5) and lem, detail)


@check("tau* expansion: each order's error falls at the predicted rate", _EQ)
def error_rates():
    exact, orders = _lambdas()
    rows, ok = [], True
    with mp.workdps(60):
        for n in (0, 1, 2):
            errs = []
            for m_ in ("1e-2", "1e-3", "1e-4"):
                M = mp.mpf(m_)
                ref = exact(M, mp.mpf(1), M)  # k0 = 1
                errs.append(float(abs(orders[n](M, mp.mpf(1), M) - ref) / ref))
            slopes = [math.log10(a / b) for a, b in zip(errs, errs[1:])]
            ok &= all(abs(s - (2 * n + 2)) < 0.02 for s in slopes)
            rows.append(f"order {n}: rel. err {errs[0]:.2e}, {errs[1]:.2e}, {errs[2]:.2e} "
                        f"(slopes {slopes[0]:.3f}, {slopes[1]:.3f}; predicted {2 * n + 2})")
    return passed(ok, "k0 = 1, mu = 1e-2, 1e-3, 1e-4: " + "; ".join(rows))


@check("exact references agree: 2F1 slip time = quadrature of the rates", _EQ)
def references_agree():
    exact, _ = _lambdas()
    with mp.workdps(30):
        a = exact(mp.mpf("0.05"), mp.mpf(1), mp.mpf("0.2"))
        b = reference_stop_time("0.05", 1, "0.2", dps=25)
        rel = abs(a - b) / a
    return passed(rel < mp.mpf(10) ** -22, note("μ = 0.05, v₀/u₀ = 0.2: τ* = ", Number(a, 20), ", rel. diff ", rel))


@check("exact law (1.3)/(1.5): leading terms kept, O(mu u0) term changed", "(1.3), (1.5)")
def exact_law():
    e = A.exact_law_stop_time()
    same_lead = all(e[law]["pivot coefficient (of u0/mu)"] == sp.Rational(16, 5)
                    and e[law]["slip coefficient (of v0)"] == 3 * sp.pi / 7 for law in e)
    psi = sp.lambdify(A.k_0, e["exact"]["Psi(k0), k0<=1"], "mpmath")
    with mp.workdps(20):
        M, K0 = mp.mpf("0.01"), mp.mpf("0.5")
        ref = reference_stop_time(M, 1, M * K0, dps=18, law="exact")
        approx = 16 / (5 * M) + 3 * mp.pi * M * K0 / 7 + M * psi(K0)
        err = abs(ref - approx)
    detail = note("$tau_star = 3*pi*u_0/(5*mu*M(0)) + 3*pi*v_0/(7*F(oo)) + mu*u_0*Psi(k_0)$: Ψ = ",
                  e['exact']['Psi(k0), k0<=1'], " (exact law, k₀ ≤ 1) vs $(24/35)*log(1 + 15*pi*k_0/16)$ (Padé); "
                  "large-k₀ log coefficient ", e['exact']['log coefficient A'], " vs ", e['pade']['log coefficient A'],
                  "; quadrature at μ = 0.01, k₀ = 0.5 differs from it by ", err, " (O(μ³))")
    return passed(same_lead and err < 10 * M**3, detail)


@check("numeric.stop_time_asymptotic: float64 = expression, within its error bound", _EQ)
def numeric_evaluator():
    from ...numeric import asymptotics as N

    exact, orders = _lambdas()
    worst_tr, ok = 0.0, True
    with mp.workdps(50):
        for m_ in (0.2, 0.01, 3e-4):
            for k0 in (0.0, 0.5, 20.0, 1e6):
                v0 = m_ * k0  # the float64 input; reference and expression at exactly this value
                M, V0 = mp.mpf(m_), mp.mpf(v0)
                ref = exact(M, mp.mpf(1), V0)
                for n in (0, 1, 2):
                    f = float(N.stop_time_asymptotic(m_, 1.0, v0, n))
                    e_expr = orders[n](M, mp.mpf(1), V0)
                    worst_tr = max(worst_tr, float(abs(f - e_expr) / e_expr))
                    ok &= float(abs(e_expr - ref) / ref) <= float(N.stop_time_error_bound(m_, n))
    return passed(ok and worst_tr < 2e-15 and codegen.is_current("numeric/_asymptotics_generated.py"),
                  note("transcription rel. error ≤ ", worst_tr, "; bounds $C_n*mu**(2*n + 2)*(1 + log(1 + 1/mu**2))**(n + 1)$, "
                       "(C₀, C₁, C₂) = ", tuple(N.ERROR_BOUND[n] for n in sorted(N.ERROR_BOUND)),
                       ", hold; generated block current"))
