"""The generated numeric code: not stale, rewrites exact, a few ulp."""

from __future__ import annotations

import io

import numpy as np
import sympy as sp

from ...generate import codegen, stable_forms
from ...derive import contact, hertz_fits
from .. import oracle
from ..verdicts import note
from ..verify import check, passed

NAMES = ("force", "moment", "moment_about_ic")


@check("generated numeric code is up to date", "codegen", alone=True)
def generated_not_stale():
    buf = io.StringIO()
    status = codegen.regenerate(check=True, stream=buf)
    return passed(status == 0, "every generated file matches its derivation" if status == 0
                  else "stale: run `contensou-sym regenerate`")


@check("stable rewrites equal the derived branches", "(1.3), (1.5), M_h")
def rewrites_exact():
    bad = []
    for nm in NAMES:
        inner, _ = contact.branches(nm)
        if sp.simplify(stable_forms.inner_form(nm).expr() - inner) != 0:
            bad.append(f"{nm} k<=1")
        if stable_forms.has_compensated_form(nm) and not stable_forms.compensated_rewrite_holds(nm):
            bad.append(f"{nm} k<=1 compensation")
    if not hertz_fits.moebius_holds():
        bad.append("t = 3S/(2k + S) = 3y/(2 + y)")
    label = {"force": "$F$", "moment": "$M$", "moment_about_ic": "$M_h$"}
    ends = [part for j, nm in enumerate(NAMES) for part in (", " if j else "", label[nm], ": ", hertz_fits.end_value(nm))]
    return passed(not bad, note("all rewrites exact; $k > 1$ in $t = 3S/(2k + S)$, end values of the fitted targets ", *ends)
                  if not bad else "not equal: " + ", ".join(bad))


@check("generated F, M, M_h within 3 ulp of mpmath", "(1.3), (1.5), M_h")
def ulp_quick():
    # the NumPy twins of the kernels: the same numbers bit for bit (tests/test_numeric_friction.py),
    # and no compilation, which keeps this check fast in a fresh environment
    from ...numeric import _friction_generated as g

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
