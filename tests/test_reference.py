"""reference.py: the friction law by quadrature of the model, against the derived closed forms.

The closed forms are SymPy's Piecewise results of ``contact`` evaluated in mpmath at twice the
precision (and more at large k, where they cancel); the reference is the 2-D quadrature of the
Hertz pressure times Coulomb's elementary force.  A second, plainer quadrature — ``mp.quad``
of the raw Cartesian integrand in polar coordinates about the contact centre — checks the
reference's change of variables.
"""

from __future__ import annotations

import ast
import importlib
import math
from pathlib import Path

import mpmath as mp
import pytest

from contensou_sym import reference as ref
from contensou_sym.reference import tanh_sinh

checks = importlib.import_module("contensou_sym.verification.checks.03_reference")

QUANTITIES = ("force", "moment", "moment_about_ic")
FUNCTIONS = {"force": ref.force, "moment": ref.moment, "moment_about_ic": ref.moment_about_ic}


# ---------------------------------------------------------------- agreement with the closed forms

@pytest.mark.parametrize("quantity", QUANTITIES)
@pytest.mark.parametrize("k", checks.K_VALUES)
def test_agrees_with_closed_form_to_40_digits(quantity, k):
    value = FUNCTIONS[quantity](k, dps=50)
    exact = checks.closed_form_value(quantity, k)
    if exact == 0:  # F(0): the forces of a pure spin cancel
        assert quantity == "force" and k == "0"
        assert abs(value) <= mp.mpf("1e-45")
    else:
        with mp.workdps(60):
            assert abs(value - exact) <= mp.mpf("1e-40") * abs(exact), (value, exact)


def test_agreement_table_and_checks():
    """The numbers the verify checks report, recomputed here: ≥ 40 digits everywhere."""
    for quantity in QUANTITIES:
        rows = checks.agreement(quantity)
        assert [kv for kv, _ in rows] == list(checks.K_VALUES)
        assert min(d for _, d in rows) >= 40, rows
    for func in (checks.reference_force, checks.reference_moment, checks.reference_moment_about_ic,
                 checks.reference_transverse_force):
        status, detail = func()
        assert status == "confirmed", detail


def test_agreeing_digits_measures_what_it_says():
    assert checks.agreeing_digits(mp.mpf("1.001"), mp.mpf(1)) == pytest.approx(3, abs=1e-9)
    assert checks.agreeing_digits(mp.mpf("1e-7"), mp.mpf(0)) == pytest.approx(7, abs=1e-9)
    assert checks.agreeing_digits(mp.mpf(2), mp.mpf(2)) == math.inf


@pytest.mark.parametrize("k", checks.K_VALUES)
def test_transverse_force_vanishes(k):
    assert abs(ref.transverse_force(k, dps=50)) <= mp.mpf("1e-45")


def test_normal_load_is_one():
    for dps in (15, 50):
        with mp.workdps(dps + 10):
            assert abs(ref.normal_load(dps) - 1) <= mp.mpf(10) ** (2 - dps)


def test_force_vanishes_at_zero():
    assert abs(ref.force(0)) <= mp.mpf("1e-45")
    assert abs(ref.transverse_force(0)) <= mp.mpf("1e-45")


def test_pure_sliding_limit():
    """k = ∞ (ω = 0): F = ∬σ dA = 1, M = T = 0, M_h = +∞; and F(k) → 1 from below."""
    assert abs(ref.force("inf") - 1) <= mp.mpf("1e-48") and abs(ref.force(math.inf, dps=20) - 1) <= mp.mpf("1e-18")
    assert ref.moment(math.inf) == 0 and ref.transverse_force(math.inf) == 0
    assert ref.moment_about_ic(mp.inf) == mp.inf
    assert ref.force("1e6") < 1


# ---------------------------------------------------------------- an independent second quadrature

def _direct(k: str, dps: int) -> list:
    """[F, T, M, M_h] by mp.quad of the raw model in polar coordinates (φ, ρ) about C.

    I at the origin, C at (k, 0): P = C + ρ(cos φ, sin φ); slip ẑ × P; dF = −σ ẑ × P/|P|.
    The singular point I is the corner (φ, ρ) = (π, k) of the subdivision.
    """
    with mp.workdps(dps):
        kk = mp.mpf(k)
        memo: dict = {}

        def density(phi, rho):
            if (phi, rho) not in memo:
                x, y = kk + rho * mp.cos(phi), rho * mp.sin(phi)
                sigma = 3 / (2 * mp.pi) * mp.sqrt(max(1 - rho * rho, 0))
                w = mp.hypot(x, y)
                fx, fy = sigma * y / w, -sigma * x / w
                memo[phi, rho] = (-fy * rho, fx * rho, -((x - kk) * fy - y * fx) * rho,
                                  -(x * fy - y * fx) * rho)
            return memo[phi, rho]

        rhos = [0, kk, 1] if kk < 1 else [0, 1]
        return [mp.quad(lambda p, r, i=i: density(p, r)[i], [0, mp.pi, 2 * mp.pi], rhos)
                for i in range(4)]


@pytest.mark.parametrize("k", ["0.5", "2"])
def test_agrees_with_plain_quadrature_about_the_contact_centre(k):
    direct = _direct(k, 15)
    F, T, M, Mh = ref.force(k, 30), ref.transverse_force(k, 30), ref.moment(k, 30), ref.moment_about_ic(k, 30)
    for d, r in ((direct[0], F), (direct[2], M), (direct[3], Mh)):
        assert abs(d - r) <= mp.mpf("1e-12") * abs(r)
    assert abs(direct[1]) <= mp.mpf("1e-12") and abs(T) <= mp.mpf("1e-25")


@pytest.mark.parametrize("k", ["0.3", "1", "3.7"])
def test_moment_transfer_between_separately_integrated_parts(k):
    """M = M_h − k F: the lever (P − C) = (P − I) + (I − C), from three different integrands."""
    F, M, Mh = ref.force(k, 30), ref.moment(k, 30), ref.moment_about_ic(k, 30)
    with mp.workdps(40):
        assert abs(M - (Mh - mp.mpf(k) * F)) <= mp.mpf("1e-28") * Mh


def test_lower_precision_is_a_rounding_of_the_higher():
    for k in ("0.7", "5"):
        lo, hi = ref.moment(k, 20), ref.moment(k, 40)
        assert abs(lo - hi) <= mp.mpf("1e-19") * hi


def test_input_types_give_the_same_value():
    values = {mp.nstr(ref.force(x, 20), 25) for x in (0.5, "0.5", mp.mpf("0.5"))}
    assert len(values) == 1
    assert ref.force(1, 20) == ref.force("1", 20) == ref.force(1.0, 20)


def test_large_and_small_k():
    """k = 1e12 and 1e-20: cancellation of 24 and 20 digits, absorbed by the exact chord sums."""
    for k, quantity in (("1e12", "moment"), ("1e-20", "force")):
        value = FUNCTIONS[quantity](k, 30)
        exact = checks.closed_form_value(quantity, k, 30)
        with mp.workdps(40):
            assert abs(value - exact) <= mp.mpf("1e-28") * exact


# ---------------------------------------------------------------- bad input, precision hygiene

@pytest.mark.parametrize("bad, message", [
    (-1, r"k must be >= 0"),
    ("-1e-30", r"k must be >= 0"),
    (-math.inf, r"k must be >= 0"),
    (math.nan, r"k must not be NaN"),
    ("nan", r"k must not be NaN"),
    ("abc", r"k must be a real number.*'abc'"),
    (None, r"k must be a real number"),
    (1 + 2j, r"k must be a real number"),
    (True, r"k must be a real number"),
])
@pytest.mark.parametrize("func", [ref.force, ref.moment, ref.moment_about_ic, ref.transverse_force])
def test_bad_k_raises(func, bad, message):
    dps = mp.mp.dps
    with pytest.raises(ValueError, match=message):
        func(bad)
    assert mp.mp.dps == dps


@pytest.mark.parametrize("bad, message", [
    (14, r"dps must be >= 15"),
    (0, r"dps must be >= 15"),
    (-50, r"dps must be >= 15"),
    (50.0, r"dps must be an integer"),
    ("50", r"dps must be an integer"),
    (True, r"dps must be an integer"),
])
def test_bad_dps_raises(bad, message):
    dps = mp.mp.dps
    for func in (ref.force, ref.moment, ref.moment_about_ic, ref.transverse_force):
        with pytest.raises(ValueError, match=message):
            func("0.5", dps=bad)
    with pytest.raises(ValueError, match=message):
        ref.normal_load(bad)
    assert mp.mp.dps == dps


def test_global_precision_untouched():
    before = (mp.mp.dps, mp.mp.prec)
    ref.force("0.25", 25)
    ref.normal_load(20)
    assert (mp.mp.dps, mp.mp.prec) == before


def test_non_convergence_raises_instead_of_returning_a_poor_value(monkeypatch):
    monkeypatch.setattr(tanh_sinh.TANH_SINH, "guess_degree", lambda prec: 1)  # cap: degree 3
    before = mp.mp.dps
    with pytest.raises(ref.QuadratureError, match="did not reach"):
        ref.moment("0.123", 40)
    assert mp.mp.dps == before


# ---------------------------------------------------------------- independence

def test_reference_imports_only_mpmath_and_the_standard_library():
    """Every module of the reference imports the standard library, mpmath and its own modules (the
    balls also python-flint), never the rest of the package."""
    folder = Path(ref.__file__).parent
    for path in sorted(folder.glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        imported = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                imported |= {alias.name.split(".")[0] for alias in node.names}
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    assert node.level == 1, f"{path.name} imports from outside the reference"
                    continue
                imported.add(node.module.split(".")[0])
        allowed = {"__future__", "math", "functools", "numbers", "mpmath"} | ({"flint"} if path.name == "balls.py" else set())
        assert imported <= allowed, (path.name, imported)