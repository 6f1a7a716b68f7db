"""The exact Hertz kernels' building blocks: the variable t, the committed fits and their check,
the a-priori rounding analysis (against exact arithmetic on random programs and inputs), the
specialisation of a program to a range (the same numbers), and the stated budget against the
measured errors."""

from __future__ import annotations

import math
import random
from fractions import Fraction

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

import contensou_sym.numeric as cn
from contensou_sym.derive import contact, hertz_fits
from contensou_sym.derive.symbols import k as K
from contensou_sym.generate import _friction_kernel_data, friction_kernels as fk
from contensou_sym.generate import straight_line as sl
from contensou_sym.generate.rounding import Interval, analyse, slopes
from contensou_sym.numeric._kernels import dekker_product_error
from contensou_sym.verification import oracle

NAMES = contact.QUANTITIES


def test_t_is_the_moebius_image_of_y():
    assert hertz_fits.moebius_holds()
    t = hertz_fits.t_of_k()
    for kk in (sp.Rational(3, 2), sp.Integer(7)):
        y = sp.sqrt(1 - 1 / kk**2)
        assert sp.simplify(t.subs(K, kk) - 3 * y / (2 + y)) == 0


@pytest.mark.parametrize("name", NAMES)
def test_targets_end_values_are_the_limits(name):
    """Ĥ(1) = lim_{k→∞} of F, M·(2k + S), M_h/k: 1, 3/5, 1 (F → 1, M ~ 1/(5k), M_h ~ k)."""
    expected = {"force": 1, "moment": sp.Rational(3, 5), "moment_about_ic": 1}[name]
    assert hertz_fits.end_value(name) == expected
    with mp.workdps(30):
        H, _ = hertz_fits.target_value(name, mp.mpf(1) - mp.mpf(10) ** -12, 30)
        assert abs(H - mp.mpf(sp.N(expected, 30))) < mp.mpf(10) ** -10


@pytest.mark.parametrize("name", NAMES)
def test_target_is_the_weighted_branch(name):
    """target_value(t) = weight · branch at k(t), against the closed form directly."""
    with mp.workdps(40):
        for t in (mp.mpf("0.01"), mp.mpf("0.5"), mp.mpf("0.97")):
            y = 2 * t / (3 - t)
            kk = 1 / mp.sqrt(1 - y * y)
            S = mp.sqrt((kk - 1) * (kk + 1))
            f = sp.lambdify(K, contact.branches(name)[1], "mpmath")(kk)
            weight = {"force": 1, "moment": 2 * kk + S, "moment_about_ic": 1 / kk}[name]
            H, _ = hertz_fits.target_value(name, t, 40)
            assert abs(H - weight * f) < mp.mpf(10) ** -35 * abs(H)


def test_committed_fits_certify_and_a_changed_digit_fails(monkeypatch):
    assert fk.data_problems() == []
    fits = dict(_friction_kernel_data.FITS)
    d, c, cert = fits["moment"]
    c = list(c)
    c[3] = math.nextafter(c[3], math.inf) * (1 + 2.0**-30)  # a coefficient moved by ~2^-30
    fits["moment"] = (d, tuple(c), cert)
    monkeypatch.setattr(_friction_kernel_data, "FITS", fits)
    problems = fk.data_problems()
    assert any("FITS['moment']" in p for p in problems), problems


@pytest.mark.parametrize("name", NAMES)
def test_model_error_is_a_quarter_ulp(name):
    _, _, (val, _) = _friction_kernel_data.FITS[name]
    assert abs(float(val)) <= 2.0**-55


# ------------------------------------------------------------------ the rounding analysis -------

def _exact(e: sl.Node, env: dict) -> Fraction:
    """The exact value of a program node (sqrt at 60 digits: the test's tolerance is far above)."""
    if isinstance(e, sl.Var):
        return env[e.name]
    if isinstance(e, sl.Const):
        return Fraction(e.value)
    if isinstance(e, sl.Bin):
        a, b = _exact(e.a, env), _exact(e.b, env)
        return {"+": a + b, "-": a - b, "*": a * b, "/": a / b}[e.op]
    if isinstance(e, sl.Call) and e.fn == "sqrt":
        with mp.workdps(60):
            a = _exact(e.args[0], env)
            return Fraction(str(mp.sqrt(mp.mpf(a.numerator) / a.denominator)))
    raise TypeError(e)


def _floating(e: sl.Node, env: dict) -> float:
    if isinstance(e, sl.Var):
        return env[e.name]
    if isinstance(e, sl.Const):
        return e.value
    if isinstance(e, sl.Bin):
        a, b = _floating(e.a, env), _floating(e.b, env)
        return {"+": a + b, "-": a - b, "*": a * b, "/": a / b}[e.op]
    if isinstance(e, sl.Call) and e.fn == "sqrt":
        return math.sqrt(_floating(e.args[0], env))
    raise TypeError(e)


def _random_program(rng: random.Random) -> sl.Program:
    x = sl.Var("x")
    c = [rng.uniform(-1, 1) for _ in range(6)]
    body = [("w", (x - 0.5) * (x + 1.25)),
            ("p", sl.horner(c, sl.Var("w"))),
            ("q", sl.sqrt(x * x + 0.75) / (3.0 + x)),
            ("r", sl.Var("p") * sl.Var("q") + (0.1 - x / 7.0))]
    return sl.Program(("x",), tuple(body), ("r",))


def test_rounding_bound_holds_against_exact_arithmetic():
    """On random programs (Horner sums of mixed signs, products, quotients, a square root) and
    random boxes, the computed float64 value of every node is within the analysis's absolute
    bound of the exact value of the program, at every sampled float of the box; and the bound is
    not vacuous (within 100× of the largest error seen)."""
    rng = random.Random(7)
    worst_ratio = 0.0
    for _ in range(12):
        prog = _random_program(rng)
        lo = rng.uniform(0.1, 3.0)
        hi = lo * (1 + rng.uniform(1e-6, 1e-2))
        bounds = analyse(prog, {"x": Interval.of(lo, hi)})
        for _ in range(60):
            x = rng.uniform(lo, hi)
            fenv, xenv = {"x": x}, {"x": Fraction(x)}
            for name, e in prog.body:
                fenv[name] = _floating(e, fenv)
                xenv[name] = _exact(e, xenv)
                err = abs(Fraction(fenv[name]) - xenv[name])
                assert err <= Fraction(bounds[name].abs), (name, x, float(err), bounds[name].abs)
                if bounds[name].abs:
                    worst_ratio = max(worst_ratio, float(err) / bounds[name].abs)
    assert worst_ratio > 0.01


def test_a_wrong_rule_is_caught():
    """The test above can fail: an analysis that forgot the rounding of a sum (bound 0 for
    fl(a + b) of two exact floats) is below the error of 0.1 + 0.2."""
    prog = sl.Program(("a",), (("s", sl.Var("a") + 0.2),), ("s",))
    b = analyse(prog, {"a": Interval.of(0.1)})["s"]
    err = abs(Fraction(0.1 + 0.2) - (Fraction(0.1) + Fraction(0.2)))
    assert 0 < err <= Fraction(b.abs)
    assert err > Fraction(b.abs) / 4


def test_slopes_are_derivatives():
    x = sl.Var("x")
    prog = sl.Program(("x",), (("y", sl.sqrt(x) * (x - 2.0) / (x + 1.0)),), ("y",))
    for x0 in (0.5, 1.5, 4.0):
        _, s = slopes(prog, {"x": Interval.of(x0)}, "x")["y"]
        exact = float(sp.diff(sp.sqrt(K) * (K - 2) / (K + 1), K).subs(K, sp.Float(x0, 30)))
        assert s.lo <= exact <= s.hi and s.hi - s.lo < 1e-12


def test_specialised_programs_give_the_same_numbers():
    """The NumPy twin's pieces are the full program with the selections of their range removed:
    on floats of each range the full and the specialised program give the same bits."""
    rng = np.random.default_rng(3)
    for names in (("force",), ("force", "moment"), ("moment_about_ic",)):
        full = fk.outer_program(names)
        for lo, hi in ((math.nextafter(1.0, 2.0), fk.K_BIG), (math.nextafter(fk.K_BIG, math.inf), 1e308)):
            part = sl.specialize(full, {"k": (lo, hi)})
            ks = np.exp(rng.uniform(math.log(lo), math.log(hi), 500))
            for kk in ks.tolist():
                e1, e2 = {"k": np.float64(kk)}, {"k": np.float64(kk)}
                for n, e in full.body:
                    e1[n] = _run(e, e1)
                for n, e in part.body:
                    e2[n] = _run(e, e2)
                for a, b in zip(full.outputs, part.outputs):
                    assert e1[a] == e2[b]


def _run(e, env):
    """A node in float64 scalars as the compiled loop runs it (both branches of a selection
    computed: an overflow or a division by zero there gives inf, not an exception)."""
    if isinstance(e, sl.Var):
        return env[e.name]
    if isinstance(e, sl.Const):
        return np.float64(e.value)
    if isinstance(e, sl.Bin):
        a, b = _run(e.a, env), _run(e.b, env)
        with np.errstate(all="ignore"):
            return {"+": np.add, "-": np.subtract, "*": np.multiply, "/": np.divide}[e.op](a, b)
    if isinstance(e, sl.Call):
        args = [_run(x, env) for x in e.args]
        with np.errstate(all="ignore"):
            return {"sqrt": np.sqrt, "min": min, "max": max, "product_error": dekker_product_error}[e.fn](*args)
    if isinstance(e, sl.Compare):
        a, b = _run(e.a, env), _run(e.b, env)
        return {"<=": a <= b, "<": a < b, ">=": a >= b, ">": a > b}[e.op]
    if isinstance(e, sl.Where):
        return _run(e.a, env) if _run(e.cond, env) else _run(e.b, env)
    raise TypeError(e)


@pytest.mark.parametrize("name", NAMES)
def test_measured_error_within_the_stated_budget(name):
    """On 3000 test points (oracle.sample_points) the error of each piece is within its model
    error plus its a-priori bound (as stated in the generated file's header)."""
    ks = oracle.sample_points(3000, seed=11)
    ks = ks[np.isfinite(ks) & (ks > 2.0**-1022)]
    err = oracle.ulp_error(getattr(cn, name)(ks), oracle.references(name, ks))
    inner, outer = fk.pieces(name)
    normal = np.abs(getattr(cn, name)(ks)) >= 2.0**-1022
    assert err[(ks <= 1) & normal].max() <= inner.model + inner.bound
    assert err[(ks > 1) & normal].max() <= outer.model + outer.bound
    assert err.max() <= oracle.ULP_BOUND[name]


# ------------------------------------------------------------------ the coefficient tables ---------

GENERATED = {"numeric/_friction_generated.py": "HERTZ_", "numeric/_split_laws_generated.py": "SPLIT_",
             "numeric/_laws_generated.py": ("FORCE_", "MOMENT_"), "numeric/_uniform_generated.py": ("UNIFORM_", "LN_")}


def _package_file(rel: str) -> str:
    from pathlib import Path

    import contensou_sym
    return (Path(contensou_sym.__file__).parent / rel).read_text(encoding="utf-8")


@pytest.mark.parametrize("rel", sorted(GENERATED))
def test_each_coefficient_is_written_once_in_its_table(rel):
    """Laid out as a libm: an approximation's coefficients are a table, defined once; the kernels
    (loops, scalars, NumPy twins) index it and repeat no coefficient as a literal."""
    import ast
    import re

    text = _package_file(rel)
    tree = ast.parse(text)
    tables = {node.targets[0].id: ast.literal_eval(node.value) for node in tree.body
              if isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Name)
              and node.targets[0].id.startswith(GENERATED[rel])}
    assert tables, "no coefficient table"
    literals = re.findall(r"(?<![\w.])-?\d+\.\d+(?:e[-+]?\d+)?", text)
    for name, values in tables.items():
        for v in values:
            if len(repr(abs(v))) > 6:   # skip short literals (0.5, 3.0) that steps of a program use too
                # written once per table that holds it (converged fits share digits, e.g. c_0)
                holders = sum(values_.count(v) for values_ in tables.values())
                assert literals.count(repr(v)) == holders, (name, v)
        assert re.search(rf"\b{name}\[{len(values) - 1}\]", text), f"{name}: last entry unused"
    assert not re.search(r"\b[A-Z]+_\w+\[\d+\]\.\d", text)


def test_tables_hold_the_committed_fits_and_the_constants():
    from contensou_sym.numeric import _friction_generated as gen, _split_laws_generated as split

    pi = sp.pi
    for name in NAMES:
        assert getattr(gen, fk.table_name(name, "outer")) == fk.coefficients(name)
    assert gen.HERTZ_C_FORCE == (float(sp.N(3 * pi / 32, 50)),)
    assert split.HERTZ_C_MOMENT == (float(sp.N(3 * pi / 128, 50)),)
    # compensated k <= 1: K_0, K_1 as hi + lo within 2^-100, K_2 rounded once (c E(v), c = 3π/128)
    for name, e in (("moment", (3, 2, 3)), ("moment_about_ic", (8, 8, -1))):
        K0h, K0l, K1h, K1l, K2 = getattr(gen, fk.table_name(name, "compensated"))
        for hi, lo, exact in ((K0h, K0l, 3 * pi / 128 * e[0]), (K1h, K1l, 3 * pi / 128 * e[1])):
            assert abs(sp.Rational(hi) + sp.Rational(lo) - exact) < sp.N(exact, 50) * sp.Rational(1, 2**100)
        assert K2 == float(sp.N(3 * pi / 128 * e[2], 50))
    for key, _, q, d, coeffs, *_ in split.LAWS:
        assert coeffs is getattr(split, f"SPLIT_{q.upper()}_{d}") and len(coeffs) == d + 1
    assert split.HERTZ_C_FORCE is gen.HERTZ_C_FORCE
    from contensou_sym.generate import ladder_laws
    from contensou_sym.numeric import _laws_generated as ladder

    for key, _, q, n, num, den, *_ in ladder.LAWS:
        tp, tq = ladder_laws.table_names(key)
        assert num is getattr(ladder, tp) and den is getattr(ladder, tq) and den[0] == 1.0


def test_a_table_used_inconsistently_is_refused():
    a = sl.coefficient_table("T", (1.0, 2.0))
    b = sl.coefficient_table("T", (1.0, 3.0))
    with pytest.raises(ValueError, match="two values at index 1"):
        sl.tables([[("y", a[1] + b[1] * a[0])]])
