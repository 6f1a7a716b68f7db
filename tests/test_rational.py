"""The ladder of rational laws: exact coefficients, physics, certified errors, near-optimality.

The committed data (``_ladder_data``) is re-derived cheaply: Padé rungs from their split by
:func:`rational.two_point_pade`, minimax laws from their free coefficients with the pivots
solved again; every law's physics is proved again (Descartes/Vincent root exclusion over ℚ[π]);
the certified maxima are compared with a dense mpmath evaluation of the *printed* (1.3)/(1.5)
(an independent transcription, confirmed equal to the derivation by the errata).
"""

from __future__ import annotations

import mpmath as mp
import pytest
import sympy as sp

from contensou_sym import pade, paper, rational
from contensou_sym.generate import _ladder_data
from contensou_sym.symbols import k
from contensou_sym.generate import ladder_laws

LAWS = [law for name in pade.QUANTITY_NAMES for law in ladder_laws.ladder(name)]
IDS = [f"{law.quantity}-{law.name}" for law in LAWS]


def test_the_ladder_reaches_degree_four_for_both_quantities():
    for name in pade.QUANTITY_NAMES:
        fams = {(law.family, law.n) for law in ladder_laws.ladder(name)}
        assert {("pade", n) for n in range(1, 5)} <= fams
        assert {("minimax", n) for n in range(2, 5)} <= fams


def test_degree_one_pade_laws_are_the_papers_fits():
    assert sp.simplify(rational.two_point_pade("force", 1, 1) - pade.force_pade()) == 0
    assert sp.simplify(rational.two_point_pade("moment", 1, 1) - pade.moment_pade()) == 0
    assert sp.simplify(ladder_laws.pade_rung("force", 1).expr() - pade.force_pade()) == 0
    assert sp.simplify(ladder_laws.pade_rung("moment", 1).expr() - pade.moment_pade()) == 0


@pytest.mark.parametrize("key", [k_ for k_ in sorted(_ladder_data.PADE) if int(k_.split(":")[1]) <= 3])
def test_committed_pade_rungs_rederive(key):
    # (every rung, to degree 7, is re-verified by the next test: it meets its 2n conditions,
    # which fix a two-point Padé law uniquely; re-deriving the high ones costs seconds each)
    name, n = key.split(":")
    split, num, den = _ladder_data.PADE[key]
    law = rational.derive_pade_rung(name, int(n), tuple(split))
    assert all(sp.simplify(a - sp.sympify(b)) == 0 for a, b in zip(law.num + law.den, num + den))


@pytest.mark.parametrize("key", sorted(_ladder_data.PADE))
def test_pade_rungs_match_their_series_terms(key):
    """B·F − numerator vanishes to the stated order at 0 and at ∞ (exact, with π symbolic)."""
    name, n = key.split(":")
    n = int(n)
    a, b = _ladder_data.PADE[key][0]
    num, den = sp.fraction(sp.cancel(ladder_laws.pade_rung(name, n).expr()))
    z, inf = pade.exact_series(name, 2 * n + 2)
    lo, lo_inf = (1, 0) if name == "force" else (0, 1)
    res0 = sp.expand(den * sum(c * k**j for j, c in enumerate(z)) - num)
    assert all(sp.simplify(res0.coeff(k, j)) == 0 for j in range(lo + a))
    assert sp.simplify(res0.coeff(k, lo + a)) != 0 or a == 2 * n  # exactly a terms, no more (generic)
    u = sp.Symbol("u", positive=True)
    d = sp.Poly(den, k).degree()
    resi = sp.expand(sp.expand(den.subs(k, 1 / u) * u**d) * sum(c * u**j for j, c in enumerate(inf))
                     - sp.expand(num.subs(k, 1 / u) * u**d))
    assert all(sp.simplify(resi.coeff(u, j)) == 0 for j in range(lo_inf + b))


@pytest.mark.parametrize("key", sorted(_ladder_data.MINIMAX))
def test_committed_minimax_laws_rederive_with_exact_end_conditions(key):
    name, n = key.split(":")
    conds, free, num, den = _ladder_data.MINIMAX[key]
    law = rational.law_from_free((name, int(n), *conds), free)
    assert all(sp.simplify(a - sp.sympify(b)) == 0 for a, b in zip(law.num + law.den, num + den))
    assert all(len(s.replace("-", "").replace(".", "").lstrip("0")) >= 25 for s in free)  # 30 digits


@pytest.mark.parametrize("law", LAWS, ids=IDS)
def test_every_law_keeps_the_physics(law):
    checks = rational.physical_checks(law.expr(), law.quantity)
    assert all(checks.values()), checks
    expected = {"value at 0", "limit at ∞", "no pole", "monotone", "F <= 1" if law.quantity == "force" else "M > 0"}
    assert set(checks) == expected


def test_physical_checks_catch_a_bad_law():
    # the two-point Padé [2/2] matching 3 terms at 0 overshoots 1 and is not monotone
    bad = rational.two_point_pade("force", 2, 3)
    checks = rational.physical_checks(bad, "force")
    assert not checks["F <= 1"] and not checks["monotone"]
    assert not rational.physical_checks(2 * pade.force_pade(), "force")["limit at ∞"]
    assert not rational.physical_checks(1 / (1 - k), "moment")["no pole"]


@pytest.mark.parametrize("poly,has", [
    ((k - 2) * (k - 3) * (k**2 + 1) * sp.pi, True),
    ((k + 2) * (k**2 - k + 1), False),
    ((k - sp.pi) ** 2 * (k + 1), True),
    (k**2 - 2 * sp.pi * k + sp.pi**2 + sp.Rational(1, 10**6), False),  # a near miss, complex pair
    (k * (k - sp.Rational(1, 1000)), True),
    (k**3 * (k + 5), False),
    (k**3 - sp.pi * k**2 + k - 1, True),
])
def test_has_positive_root(poly, has):
    assert rational.has_positive_root(poly) is has


def _printed_exact(name: str):
    lo, hi = paper.printed_force() if name == "force" else paper.printed_moment()
    f_lo, f_hi = (sp.lambdify(k, sp.simplify(x), "mpmath") for x in (lo, hi))

    def F(x):
        with mp.workdps(40 + int(4 * max(0, mp.log10(max(x, 1))))):
            x = mp.mpf(x)
            return +(f_lo(x) if x <= 1 else f_hi(x))
    return F


@pytest.mark.parametrize("law", LAWS, ids=IDS)
def test_certified_error_against_an_independent_dense_evaluation(law):
    val, kmax = (mp.mpf(x) for x in _ladder_data.CERTIFIED[f"{law.quantity}:{law.family}:{law.n}"])
    F = _printed_exact(law.quantity)
    with mp.workdps(30):
        num = [mp.mpf(str(sp.N(c, 40))) for c in law.num][::-1]
        den = [mp.mpf(str(sp.N(c, 40))) for c in law.den][::-1]

        def e(x):
            x = mp.mpf(x)
            t = x / (1 + x)
            R = (t if law.quantity == "force" else 1 - t) * mp.polyval(num, t) / mp.polyval(den, t)
            return R / F(x) - 1
        grid = [mp.mpf(10) ** (mp.mpf(i) / 25) for i in range(-100, 101)]
        grid += [mp.mpf(i) / 250 for i in range(1, 750)]
        worst = max(abs(e(x)) for x in grid)
        assert worst <= abs(val) * (1 + mp.mpf(10) ** -15)
        assert worst >= abs(val) * (1 - mp.mpf(10) ** -2)
        if mp.isfinite(kmax) and kmax > 0:
            assert abs(e(kmax) - val) <= abs(val) * mp.mpf(10) ** -15


@pytest.mark.parametrize("key", sorted(_ladder_data.MINIMAX))
def test_minimax_laws_equioscillate(key):
    """de la Vallée Poussin: the error alternates n_free + 1 times with the same |e|, so no law
    of the family (same end conditions) does better: the committed law is the best one."""
    name, n = key.split(":")
    law = ladder_laws.minimax_law(name, int(n))
    spec = (name, int(n), *law.split)
    rep = pade.error_report(law.expr(), name, "rel", n=400)
    e0, _ = pade.end_values(law.expr(), name, "rel")
    pts = ([mp.mpf(sp.N(e0, 30))] if e0 != 0 else []) + [x.value for x in rep.extrema]  # in order of k
    level = [v for v in pts if abs(v) >= abs(rep.value) * (1 - mp.mpf(10) ** -9)]
    assert len(level) >= rational._n_free(spec) + 1
    assert all(mp.sign(a) == -mp.sign(b) for a, b in zip(level, level[1:]))


def test_ladder_improves_with_degree():
    for name in pade.QUANTITY_NAMES:
        errs = [abs(mp.mpf(_ladder_data.CERTIFIED[f"{name}:minimax:{n}"][0]))
                for n in range(2, rational.MAX_DEGREE + 1) if f"{name}:minimax:{n}" in _ladder_data.CERTIFIED]
        assert errs == sorted(errs, reverse=True)
        assert errs[-1] < 1e-3


def test_bad_arguments():
    with pytest.raises(ValueError, match="a must be"):
        rational.two_point_pade("force", 2, 4)
    with pytest.raises(ValueError, match="quantity"):
        ladder_laws.ladder("torque")
