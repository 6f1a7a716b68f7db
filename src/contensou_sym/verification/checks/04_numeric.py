"""The generated numeric code: not stale, rewrites exact, a few ulp."""

from __future__ import annotations

import io

import numpy as np
import sympy as sp

from ...generate import codegen, stable_forms
from ...derive import contact
from ...derive.symbols import k
from .. import oracle
from ..verdicts import note
from ..verify import check, passed

NAMES = ("force", "moment", "moment_about_ic")


@check("generated numeric code is up to date", "codegen", alone=True)
def generated_not_stale():
    buf = io.StringIO()
    status = codegen.regenerate(check=True, stream=buf)
    return passed(status == 0, "numeric/_generated.py matches the derivation" if status == 0
                  else "stale: run `contensou-sym regenerate`")


@check("stable rewrites equal the derived branches", "(1.3), (1.5), M_h")
def rewrites_exact():
    bad = []
    for nm in NAMES:
        inner, outer = contact.branches(nm)
        if sp.simplify(stable_forms.inner_form(nm).expr() - inner) != 0:
            bad.append(f"{nm} k<=1")
        if not stable_forms.compensated_rewrite_holds(nm):
            bad.append(f"{nm} k<=1 compensation")
        nf = stable_forms.near_form(nm)
        if sp.simplify(nf.A.expr() * sp.asin(1 / k) + nf.B.expr() * sp.sqrt(k**2 - 1) - outer) != 0:
            bad.append(f"{nm} 1<k<=k_c")
        if not stable_forms.series_rewrite_holds(nm, N=10):
            bad.append(f"{nm} series")
    if not stable_forms.theta_star_rewrite_holds():
        bad.append("$theta_star = 2*atan(1/(k + sqrt((k - 1)*(k + 1))))$")
    kcs = [part for j, nm in enumerate(NAMES) for part in (", " if j else "", f"{nm}: $k_c$ = ", stable_forms.near_form(nm).k_c)]
    return passed(not bad, note("all rewrites exact; ", *kcs) if not bad else "not equal: " + ", ".join(bad))


@check("generated F, M, M_h within 3 ulp of mpmath", "(1.3), (1.5), M_h")
def ulp_quick():
    # the NumPy twins of the kernels: the same numbers bit for bit (tests/test_numeric_friction.py),
    # and no compilation, which keeps this check fast in a fresh environment
    from ...numeric import _generated as g

    ks = oracle.sample_points(300, seed=3)
    worst = {}
    for nm in NAMES:
        with np.errstate(all="ignore"):
            vals = getattr(g, f"{nm}_array")(ks)[0]
        err = oracle.ulp_error(vals, oracle.references(nm, ks))
        worst[nm] = (float(err.max()), float(ks[int(np.argmax(err))]))
    ok = all(w <= oracle.ULP_BOUND[nm] for nm, (w, _) in worst.items())
    return passed(ok, f"{len(ks)} points incl. 0, subnormals, 1±1e-12, thresholds, 1e300, inf; max ulp: "
                  + ", ".join(f"{nm} {w:.2f} (k={kk:.3g})" for nm, (w, kk) in worst.items()))
