"""Section 1: the fits (1.4), (1.6), their errors, and the ladder of rational laws."""

from __future__ import annotations

import mpmath as mp
import sympy as sp

from ...derive import pade, rational
from .. import paper
from ... import reference
from ...derive.calculus import is_zero
from ...derive.symbols import N, eps, f, k
from ..verdicts import Number, note
from ..verify import check, passed
from ...generate import ladder_laws


@check("(1.4) derived from F'(0) and F(oo)", "(1.4)")
def force_pade_coefficients():
    fit, c = pade.force_pade(), pade.pade_conditions()
    ok = is_zero(sp.diff(fit, k).subs(k, 0) - c["F'(0)"]) and is_zero(sp.limit(fit, k, sp.oo) - c["F(oo)"])
    same = is_zero(paper.printed_force_pade()[0] - N * f * fit)
    return passed(ok and same, note("$alpha*k/(1 + beta*k)$ with F′(0) = ", c["F'(0)"], ", F(∞) = 1 gives ", fit,
                                    f"; printed (1.4) {'equal' if same else 'DIFFERENT'}"))


@check("(1.6) derived from M(0) and kM(oo)", "(1.6)")
def moment_pade_coefficients():
    fit, c = pade.moment_pade(), pade.pade_conditions()
    ok = is_zero(fit.subs(k, 0) - c["M(0)"]) and is_zero(sp.limit(k * fit, k, sp.oo) - c["kM(oo)"])
    printed = paper.printed_moment_pade()[0]
    lacks_f = is_zero(printed * f - N * f * eps * fit)
    return passed(ok and lacks_f, note("$A/(1 + B*k)$ with $M(0) = 3*pi/16$, $k*M -> 1/5$ gives ", fit, "; the printed "
                                       "first form $3*pi*N*eps/(16 + 15*pi*k)$ lacks the factor f"), printed_differs=True)


@check("max errors of (1.4), (1.6) vs first-principles quadrature", "(1.4), (1.6)")
def paper_fit_errors_independent():
    # The maxima come from findroot on e'(k) of the derived closed forms; here the error at
    # each reported argmax is recomputed from reference.py (2-D quadrature of the raw Coulomb
    # law, no shared code) and must agree to 10 digits.
    errs = pade.paper_fit_errors()
    fits = {"force": pade.force_pade(), "moment": pade.moment_pade()}
    worst, parts = mp.mpf(0), []
    with mp.workdps(30):
        for (q, kind), rep in errs.items():
            approx = mp.mpf(sp.N(fits[q].subs(k, sp.Float(mp.nstr(rep.k, 30), 30)), 30))
            exact = (reference.force if q == "force" else reference.moment)(rep.k, dps=25)
            e = approx / exact - 1 if kind == "rel" else approx - exact
            worst = max(worst, abs(e - rep.value) / abs(rep.value))
            parts += ["; " if parts else "", f"{q} {kind} ", Number(rep.value, 6), " at k = ", Number(rep.k, 6)]
    return passed(worst < 1e-10, note(*parts, " (agree to ", Number(worst, 2), ")"))


@check("ladder laws keep F(0)=0, F->1, M(0)=3pi/16, M~1/(5k), no pole", "ladder")
def ladder_end_values_and_poles():
    # On the committed t-form F = t·P/Q, M = (1 − t)·P/Q (t = k/(1+k)): F(0) = 0 by the factor t;
    # F(∞) = P(1)/Q(1) = 1, M(0) = P(0) = 3π/16, kM → P(1)/Q(1) = 1/5, checked exactly over ℚ(π);
    # no pole: Σ q_j k^j (1 + k)^(n−j) = (1 + k)^n Q(k/(1+k)) has no root in [0, ∞) (Descartes /
    # Vincent, exact).  The tests prove the rest (monotone, F ≤ 1) on every law.
    bad, count = [], 0
    c = pade.pade_conditions()

    def zero(x) -> bool:
        return rational.pi_value(rational.kpi_poly(x), 0) == 0

    for name in pade.QUANTITY_NAMES:
        for law in ladder_laws.ladder(name):
            count += 1
            s1 = c["F(oo)"] if name == "force" else c["kM(oo)"]
            ok = zero(sum(law.num) - s1 * sum(law.den))
            if name == "moment":
                ok &= zero(law.num[0] - c["M(0)"] * law.den[0])
            qk = sum(cf * k**j * (1 + k) ** (law.n - j) for j, cf in enumerate(law.den))
            ok &= rational.pi_value(rational.kpi_poly(qk), 0) != 0 and not rational.has_positive_root(qk)
            if not ok:
                bad.append(f"{name} {law.name}")
    return passed(not bad, f"{count} laws; failing: {', '.join(bad) or 'none'}")


@check("ladder certified max errors recomputed", "ladder")
def ladder_certified_errors():
    # The committed maximum of each law is re-evaluated at its argmax, and a coarse grid in
    # t (different from the certification grid) must not exceed it.
    from ...generate import _ladder_data

    worst_gap, worst_excess, count = mp.mpf(0), mp.mpf(-1), 0
    with mp.workdps(30):
        ts = [mp.mpf(i) / 97 for i in range(1, 97)]
        for name in pade.QUANTITY_NAMES:
            for law in ladder_laws.ladder(name):
                val, kmax = (mp.mpf(x) for x in _ladder_data.CERTIFIED[f"{name}:{law.family}:{law.n}"])
                num = [mp.mpf(str(sp.N(x, 40))) for x in law.num][::-1]
                den = [mp.mpf(str(sp.N(x, 40))) for x in law.den][::-1]

                def e(kk, name=name, num=num, den=den):
                    t = kk / (1 + kk)
                    w = t if name == "force" else 1 - t
                    return w * mp.polyval(num, t) / mp.polyval(den, t) / pade.exact_value(name, kk, 30) - 1
                if mp.isfinite(kmax) and kmax > 0:
                    worst_gap = max(worst_gap, abs(e(kmax) - val) / abs(val))
                worst_excess = max(worst_excess, max(abs(e(t / (1 - t))) for t in ts) / abs(val) - 1)
                count += 1
    return passed(worst_gap < 1e-12 and worst_excess <= 0,
                  note(f"{count} laws: value at argmax reproduced to ", Number(worst_gap, 2),
                       "; grid max / certified max − 1 ≤ ", worst_excess))


@check("numeric ladder coefficients = exact ones rounded", "ladder")
def numeric_ladder_coefficients():
    from ...numeric import _laws_generated as gen

    rows = {row[0]: row for row in gen.LAWS}
    bad = []
    for name in pade.QUANTITY_NAMES:
        for law in ladder_laws.ladder(name):
            row = rows.get(f"{name}:{law.family}:{law.n}")
            exact = [float(sp.N(c, 30)) for c in law.num], [float(sp.N(c, 30)) for c in law.den]
            if row is None or (list(row[4]), list(row[5])) != exact:
                bad.append(law.name)
    return passed(not bad and len(rows) == sum(len(ladder_laws.ladder(q)) for q in pade.QUANTITY_NAMES),
                  f"{len(rows)} laws in numeric/_laws_generated.py; mismatched: {', '.join(bad) or 'none'}")
