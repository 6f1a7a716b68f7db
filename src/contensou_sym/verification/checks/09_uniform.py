"""Beyond Hertz: the uniform-pressure law and the sliding–spinning disk, against the literature.

Farkas, Bartels, Unger & Wolf, Phys. Rev. Lett. 90, 248302 (2003) (and Weidman & Malhotra, Phys.
Rev. Lett. 95, 264303 (2005)) print the terminal ratio v/(aω) ≈ 0.653 of a uniform disk (κ² = 1/2)
sliding and spinning on its face under uniform pressure.  Here it is derived from the closed forms
of :mod:`contensou_sym.contact` (``pressure="uniform"``), checked against the first-principles
quadrature of :mod:`contensou_sym.reference`, and compared with the printed digits.
"""

from __future__ import annotations

import mpmath as mp
import sympy as sp

from ...generate import codegen
from ... import numeric, reference
from ...derive import uniform
from ..verdicts import Number, note
from ..verify import check, passed

#: The value printed in the literature, to its printed digits.
PUBLISHED_TERMINAL_RATIO = "0.653"
_CITATION = "PRL 90 248302 (2003)"


@check("uniform disk: terminal ratio v/(a omega) = 0.653", _CITATION)
def terminal_ratio():
    kstar = uniform.disk_terminal_ratio(sp.Rational(1, 2), "uniform", dps=30)
    digits = len(PUBLISHED_TERMINAL_RATIO.split(".")[1])
    with mp.workdps(40):
        printed = mp.mpf(PUBLISHED_TERMINAL_RATIO)
        agrees = abs(kstar - printed) <= mp.mpf(10) ** (-digits) / 2
        # the fixed point of the reference quadrature (no closed forms) at the derived k*
        g = reference.force(kstar, 35, "uniform") / 2 - kstar * reference.moment(kstar, 35, "uniform")
        numeric_err = abs(mp.mpf(numeric.disk_terminal_ratio(0.5)) / kstar - 1)
    ok = agrees and abs(g) < mp.mpf("1e-28") and numeric_err < mp.mpf("1e-14")
    return passed(ok, note("k* = ", Number(kstar, 20), f" (printed {PUBLISHED_TERMINAL_RATIO}); reference κ²F − kM at k* = ",
                           Number(g, 2), "; float64 relative error ", Number(numeric_err, 2)))


@check("uniform disk: regimes in kappa^2 from F'(0), M(0), lim kM", _CITATION)
def regimes():
    lo, hi = uniform.disk_thresholds("uniform")
    L = uniform.limits("uniform")
    ok = (lo, hi) == (sp.Rational(1, 4), sp.Rational(2, 3)) and L["dF0"] == 1 and L["M0"] == sp.Rational(2, 3)
    ok = ok and numeric.disk_terminal_ratio(0.7) == 0.0 and numeric.disk_terminal_ratio(0.2) == float("inf")
    ok = ok and codegen.is_current("numeric/_uniform_generated.py")
    return passed(ok, note("k → ∞ at the common stop for κ² ≤ ", lo, " (the spin dies faster), k → 0 for κ² ≥ ", hi,
                           " (the slip dies faster), k → k* in between; F′(0) = ", L['dF0'], ", M(0) = ", L['M0'],
                           ", lim kM = ", L['kM_inf']))


#: Weidman & Malhotra print the regime boundaries in the normalised radius of gyration κ and the
#: range of the annulus's terminal ratio (radius ratio η from 0 to 1).
PUBLISHED_KAPPA_BOUNDS = ("sqrt(2/3)", "1/2")
PUBLISHED_ANNULUS_RANGE = ("0.653", "1")
_WM = "Weidman & Malhotra (2005/2007)"


@check("uniform disk: regimes kappa = sqrt(2/3), 1/2 and the annulus from 0.653 to 1", _WM)
def weidman_malhotra():
    lo, hi = uniform.disk_thresholds("uniform")
    bounds = tuple(sp.sympify(b) for b in PUBLISHED_KAPPA_BOUNDS)
    ok = sp.simplify(sp.sqrt(hi) - bounds[0]) == 0 and sp.simplify(sp.sqrt(lo) - bounds[1]) == 0
    with mp.workdps(25):
        ends = [uniform.annulus_terminal_ratio(b, dps=16) for b in ("0", "0.999")]
        mid = [uniform.annulus_terminal_ratio("0.5", dps=16)]
        first, last = (mp.mpf(x) for x in PUBLISHED_ANNULUS_RANGE)
        ok = ok and abs(ends[0] - first) < mp.mpf("5e-4") and abs(ends[1] - last) < mp.mpf("1e-3")
        ok = ok and all(a < b for a, b in zip([ends[0], *mid], [*mid, ends[1]]))
    return passed(ok, note("κ₀ = ", sp.sqrt(hi), ", κ∞ = ", sp.sqrt(lo), " (printed ", bounds[0], ", ", bounds[1],
                           "); annulus k* = ", Number(ends[0], 6), " (η = 0) … ", Number(ends[1], 6),
                           f" (η = 0.999), increasing (printed {PUBLISHED_ANNULUS_RANGE[0]} to {PUBLISHED_ANNULUS_RANGE[1]})"))
