"""Section 1: the contact integrals derived from the model, and the printed formulas (1.1)–(1.5)."""

from __future__ import annotations

import mpmath as mp
import sympy as sp

from ...derive import contact
from .. import paper
from ...derive.calculus import is_zero
from ...derive.symbols import N, k, q, t, theta
from ..verdicts import note
from ..verify import check, passed


@check("Hertz pressure integrates to the load N", "sigma (section 1)")
def hertz_normalisation():
    total = contact.normal_load()
    return passed(is_zero(total - N), note("∬ σ dA over the disk = ", total))


@check("Q_1, Q_2 closed forms vs mpmath quadrature", "(1.2)")
def q_integrals_numerically():
    # The closed forms come from a checked antiderivative; here they are also compared with
    # a direct tanh-sinh quadrature of the printed Q_n at a few (theta, k).
    worst = mp.inf
    with mp.workdps(30):
        for n in (1, 2):
            Qn = sp.lambdify((theta, k), contact.Q(n), "mpmath")
            lo, hi = (sp.lambdify((theta, k), e, "mpmath") for e in contact.chord_ends())
            rad = sp.lambdify((t, theta, k), paper.printed_radicand().subs(q, t), "mpmath")
            for th, kk in ((0.3, 0.5), (1.2, 0.9), (0.05, 3.0), (2.5, 0.2)):
                th, kk = mp.mpf(th), mp.mpf(kk)
                if kk * abs(mp.sin(th)) >= 1:
                    continue
                direct = mp.quad(lambda qq: mp.sqrt(max(rad(qq, th, kk), 0)) * qq**n, [lo(th, kk), hi(th, kk)])
                closed = Qn(th, kk)
                worst = min(worst, -mp.log10(abs(direct - closed) / abs(closed)))
    return passed(worst > 25, f"closed forms agree with quadrature to {float(worst):.1f} digits")


@check("transverse force vanishes", "(1.1)")
def transverse_force_zero():
    tf = contact.transverse_force()
    return passed(is_zero(tf), note("integral of the component along IC = ", tf, " on both branches"))


@check("moment about C = moment about I - h F", "(1.5)")
def moment_transfer():
    ok = all(is_zero(m - (mh - k * f_)) for m, mh, f_ in zip(
        contact.branches("moment"), contact.branches("moment_about_ic"), contact.branches("force")))
    return passed(ok, "$M = M_h - k*F$ on both branches (M about the contact centre, $M_h$ about I)")


@check("printed formulas of section 1", "(1.1)-(1.5)")
def section1_errata():
    rows = []
    # the claims in words of section 1 are checked with mpmath in 02_analysis
    for e in paper.errata("section1", "section1_pade"):
        rows.append((f"printed {e.equation}", e.equation.split(" ")[0], e.status, e.note or e.detail))
    return rows
