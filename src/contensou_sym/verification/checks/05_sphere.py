"""Section 2: the rolling sphere — (2.1)–(2.8), first integrals, exact slip time, numeric twin.

Symbolic claims are checked exactly (``simplify(...) == 0``); the closed-form slip time and the
numeric evaluator are compared with the first-principles reference (Taylor integration of (2.6)
in mpmath, :func:`contensou_sym.reference.stop_time`).
"""

from __future__ import annotations

import mpmath as mp
import numpy as np
import sympy as sp

from .. import paper
from ... import reference
from ...derive import similarity, sphere
from ...derive.calculus import is_zero
from ...numeric import sphere as ns
from ...derive.symbols import mu, u_0, v_0
from ..verdicts import note
from ..verify import check, passed


@check("Newton-Euler gives (2.6); alpha, omega_x, 7R omega_y + 5v constant", "(2.5)-(2.6)", "2")
def sphere_equations():
    rows = [e for e in paper.section2_errata() if e.equation in ("(2.1)", "(2.3)", "(2.4) M_x, M_y", "(2.4) M_z",
                                                         "(2.5)", "tau", "(2.6)", "first integrals")]
    bad = [e.equation for e in rows if e.status != "confirmed"]
    fi = all(is_zero(d) for _, d in sphere.first_integrals().values())
    return passed(not bad and fi and len(rows) == 8,
                  "printed (2.1), (2.3)-(2.6), τ and the first integrals confirmed (ν read as v; (2.2) names the "
                  "slip speed u, a typo)" if not bad else f"not confirmed: {', '.join(bad)}")


@check("quadratures for omega_y, x, y (alpha = 0)", "section 2 quadratures", "2")
def sphere_quadratures():
    res = sphere.quadrature_rates_check()
    rows = [e for e in paper.section2_errata() if e.equation.startswith("quadrature")]
    ok = all(r == 0 for r in res.values()) and all(e.status == "confirmed" for e in rows)
    return passed(ok, "$omega_y = (C - 5*v)/(7*R)$, $x = x_0 + (1/7)*Integral(2*v + C, t)$ and $y = y_0 - R*omega_x*t$ all hold")


@check("similarity reduction: exact orbits, slip-time PDE", "q = v/u, p = ln v", "2")
def similarity_reduction():
    r1, r2 = similarity.stop_time_rate_residual()
    hyp = similarity.hypergeometric_identity_residual()
    sym = similarity.scaling_residuals()
    ok = r1 == 0 and r2 == 0 and hyp == 0 and sym == (0, 0)
    c = similarity.stop_time_parts()
    return passed(ok, note("τ* = u₀[", c['T0'], " + ", c['T1'], " q − (24/(5μ))(₂F₁(1, e; 1+s; −bq/a) − 1)] satisfies "
                           "u̇ ∂τ*/∂u + v̇ ∂τ*/∂v = −1 and $tau_star(u, 0) = 16*u/(5*mu)$ exactly"))


@check("rays of (2.7) and the approach to u = v = 0", "(2.7)-(2.8)", "2")
def rays_and_end_of_slip():
    rays = similarity.ray_solutions()
    interior = [r for r in rays if r[0] != 0 and r[1] != 0]
    es = similarity.end_of_slip()
    ok = (len(rays) == 3 and len(interior) == 1
          and sp.solve(sp.Eq(interior[0][1], 0), mu) == [sp.sqrt(sp.Rational(14, 5))]
          and is_zero(es["v_beta_exponent"] - 14 / (5 * mu**2)))
    return passed(ok, "rays: $(0, 1/(105*pi))$, $(1/(40*mu**3), 0)$ and one with B < 0 for μ² < 14/5; "
                      "$v ~ beta**(-14/(5*mu**2))$, not 1/β as printed; u, v still vanish at the same finite τ*",
                  printed_differs=True)


@check("closed-form slip time vs Taylor-series reference", "tau*", "2")
def stop_time_vs_reference():
    f = sp.lambdify((mu, u_0, v_0), similarity.stop_time(), "mpmath")
    worst = mp.mpf(0)
    with mp.workdps(30):
        for m_, u_, v_ in ((0.05, 1.0, 1.0), (0.9, 0.2, 3.0)):
            ref = reference.stop_time(m_, u_, v_, law="pade", dps=30)
            worst = max(worst, abs(f(mp.mpf(m_), mp.mpf(u_), mp.mpf(v_)) - ref) / ref)
    return passed(worst < mp.mpf(10) ** -25, note("relative difference ", worst, " at 30 digits"))


@check("numeric.stop_time / trajectory (Padé law, closed form) vs reference (1e-13)", "tau*, (u, v)(tau)", "2")
def numeric_vs_reference():
    worst = 0.0
    for m_, u_, v_ in ((1e-4, 3.0, 0.2), (1.0, 1e3, 1e3)):
        ref = reference.stop_time(m_, u_, v_, law="pade", dps=30)
        worst = max(worst, float(abs(ns.stop_time(m_, u_, v_, law="pade") - ref) / ref))
    T = ns.stop_time(0.6, 7.0, 0.3, law="pade")
    for t in (0.1 * T, 0.5 * T):
        U, V = ns.trajectory(0.6, 7.0, 0.3, t, law="pade")
        ru, rv = reference.trajectory(0.6, 7.0, 0.3, float(t), law="pade", dps=30)
        worst = max(worst, float(abs(U - ru) / ru), float(abs(V - rv) / rv))
    return passed(worst <= 1e-13 and np.isfinite(worst), f"worst relative error {worst:.2e}")
