"""Section 1: the closed forms F (1.3), M (1.5), M_h against the first-principles quadrature.

:mod:`contensou_sym.reference` integrates the Hertz pressure times Coulomb's elementary force
over the contact disk in mpmath, sharing no code with the derivation; here its values at
dps = 50 are compared with the Piecewise results of :mod:`contensou_sym.contact`, evaluated in
mpmath at a precision high enough to absorb the closed forms' own cancellation at large k.
"""

from __future__ import annotations

from functools import lru_cache

import mpmath as mp
import sympy as sp

from ...derive import contact
from ... import reference
from ...derive.symbols import k
from ..verdicts import note
from ..verify import check, passed

#: The k of the acceptance test, as strings so that 1 ± 1e-10 are exact decimals.
K_VALUES = ("0", "1e-6", "0.1", "0.5", "0.9", "0.9999999999", "1", "1.0000000001",
            "1.1", "2", "10", "1e3", "1e6")
DPS = 50
REQUIRED_DIGITS = 40
_REFERENCE = {"force": reference.force, "moment": reference.moment,
              "moment_about_ic": reference.moment_about_ic}


@lru_cache(maxsize=None)
def _closed_form(quantity: str):
    return sp.lambdify(k, contact.quantity(quantity), "mpmath")


def closed_form_value(quantity: str, k_value: str, dps: int = DPS) -> mp.mpf:
    """The derived Piecewise at k, in mpmath, at 2·dps digits and 4·log10 k more for k > 1:
    there the terms of M reach ~k³ while M ~ 1/(5k), a cancellation of 4·log10 k digits."""
    with mp.workdps(20):
        extra = 4 * max(0, int(mp.ceil(mp.log10(mp.mpf(k_value))))) if mp.mpf(k_value) > 0 else 0
    with mp.workdps(2 * dps + extra):
        return _closed_form(quantity)(mp.mpf(k_value))


def agreeing_digits(value: mp.mpf, exact: mp.mpf) -> float:
    """−log10 of the relative difference (absolute where the exact value is 0); inf if equal."""
    with mp.workdps(2 * DPS):
        diff = abs(value - exact)
        if diff == 0:
            return float("inf")
        return float(-mp.log10(diff / abs(exact) if exact != 0 else diff))


def agreement(quantity: str, dps: int = DPS) -> list[tuple[str, float]]:
    """[(k, digits)] of agreement between reference and closed form over :data:`K_VALUES`."""
    return [(kv, agreeing_digits(_REFERENCE[quantity](kv, dps), closed_form_value(quantity, kv, dps)))
            for kv in K_VALUES]


def _agreement_check(quantity: str) -> tuple[str, str]:
    rows = agreement(quantity)
    k_worst, worst = min(rows, key=lambda row: row[1])
    return passed(worst >= REQUIRED_DIGITS,
                  f"worst {worst:.1f} agreeing digits at k = {k_worst} ({len(rows)} values of k, dps {DPS})")


@check("reference = closed form F, >= 40 digits", "(1.3)")
def reference_force():
    return _agreement_check("force")


@check("reference = closed form M, >= 40 digits", "(1.5)")
def reference_moment():
    return _agreement_check("moment")


@check("reference = closed form M_h, >= 40 digits", "(1.5) M_h")
def reference_moment_about_ic():
    return _agreement_check("moment_about_ic")


@check("reference: transverse force vanishes", "(1.1)")
def reference_transverse_force():
    sizes = [(kv, abs(reference.transverse_force(kv, DPS))) for kv in K_VALUES]
    k_worst, worst = max(sizes, key=lambda row: row[1])
    return passed(worst <= mp.mpf(10) ** -45,
                  note("largest |T|/(Nf) = ", worst, f" at k = {k_worst} ({len(sizes)} values of k)"))
