"""The committed rational ladder: its data, the check of that data, and its float64 kernels.

The laws of :mod:`contensou_sym.derive.rational` as committed in :mod:`._ladder_data` (the
two-point Padé splits with their exact t-form coefficients, the Remez fits as 30-digit free
coefficients, the certified maximum of each), read back as exact laws (:func:`ladder`),
re-certified without refitting (:func:`ladder_data_problems`), and printed as float64 kernels with
an a-priori bound of their rounding (:func:`numeric_source`: ``numeric/_laws_generated.py``).
``python -m contensou_sym.generate.ladder_laws`` refits (Remez, minutes) and writes both files.
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import lru_cache
from pathlib import Path
from typing import Sequence

import mpmath
import sympy as sp

from ..derive import pade
from ..derive.calculus import DerivationError, is_zero
from ..derive.pade import QUANTITY_NAMES
from ..derive.rational import MAX_DEGREE, Law, fit_all, law_from_free
from . import _ladder_data
from .straight_line import table_lines

__all__ = ["pade_rung", "minimax_law", "ladder", "ladder_data_source", "committed_ladder_data_source",
           "write_ladder_data", "ladder_data_problems", "proved_row_problems", "kernel_rounding_bound",
           "float_up", "numeric_source", "main"]


@lru_cache(maxsize=None)
def pade_rung(name: str, n: int) -> Law | None:
    """The two-point Padé law of degree n on the ladder, as committed in ``_ladder_data.PADE``
    (split and exact t-form coefficients over ℚ(π); the tests re-derive them with
    :func:`two_point_pade`).

    The rung of degree 1 of the force is the fit (1.4), F = 3πk/(8 + 3πk); that of the moment (1.6):

    >>> from contensou_sym.derive.symbols import k
    >>> law = pade_rung("force", 1)
    >>> law.num, law.den, law.split
    ((3*pi/8,), (1, -1 + 3*pi/8), (1, 1))
    >>> sp.simplify(law.expr() - 3 * sp.pi * k / (8 + 3 * sp.pi * k))
    0
    >>> sp.simplify(pade_rung("moment", 1).expr() - 3 * sp.pi / (16 + 15 * sp.pi * k))
    0
    >>> pade_rung("force", 99) is None
    True
    """
    entry = _ladder_data.PADE.get(f"{name}:{n}")
    if entry is None:
        return None
    split, num, den = entry
    return Law(name, "pade", n, tuple(sp.sympify(c) for c in num), tuple(sp.sympify(c) for c in den),
               tuple(split))


@lru_cache(maxsize=None)
def minimax_law(name: str, n: int) -> Law | None:
    """The committed minimax law of degree n (None if not fitted; M of degree 1 is (1.6)).

    The minimax force law of degree 1 has the form ck/(1 + ck) (t-form P = c, Q = 1 + (c − 1)t),
    with c fitted to 30 digits:

    >>> law = minimax_law("force", 1)
    >>> law.family, law.n, law.split, float(law.num[0]) == float(1 + law.den[1])
    ('minimax', 1, (0, 1), True)
    >>> minimax_law("moment", 1) is None
    True
    """
    entry = _ladder_data.MINIMAX.get(f"{name}:{n}")
    if entry is None:
        return None
    conds, _free, num, den = entry
    return Law(name, "minimax", n, tuple(sp.sympify(c) for c in num), tuple(sp.sympify(c) for c in den),
               tuple(conds))


def ladder(name: str) -> list[Law]:
    """Every committed law for ``name``, two-point Padé and minimax, by increasing degree.

    >>> [(law.family, law.n) for law in ladder("force")][:4]
    [('pade', 1), ('minimax', 1), ('pade', 2), ('minimax', 2)]
    >>> ladder("torque")
    Traceback (most recent call last):
        ...
    ValueError: quantity must be one of 'force', 'moment', got 'torque'
    """
    pade.check_quantity(name)
    out = []
    for n in range(1, MAX_DEGREE + 1):
        for law in (pade_rung(name, n), minimax_law(name, n)):
            if law is not None:
                out.append(law)
    return out


DATA_PATH = Path(__file__).with_name("_ladder_data.py")
DATA_TABLES = ("PADE", "MINIMAX", "CERTIFIED", "PROVED")


def ladder_data_source(data: dict) -> str:
    """Text of :mod:`contensou_sym._ladder_data` for the fitted and certified ``data``.

    >>> text = ladder_data_source({"PADE": {"force:1": ((1, 1), ("3*pi/8",), ("1", "-1 + 3*pi/8"))}})
    >>> print(text[text.index("PADE = {"):].strip())
    PADE = {
        'force:1': ((1, 1), ('3*pi/8',), ('1', '-1 + 3*pi/8')),
    }
    <BLANKLINE>
    MINIMAX = {
    }
    <BLANKLINE>
    CERTIFIED = {
    }
    <BLANKLINE>
    PROVED = {
    }
    """
    lines = ['"""The committed rational ladder (generated: ``python -m contensou_sym.generate.ladder_laws``; do not edit).',
             "",
             "PADE         ((a, b), P, Q): the two-point Padé law of degree n matching a terms at k = 0 and b",
             "             at k = ∞, with its exact t-form coefficients (sympy strings, see rational.Law)",
             "MINIMAX      ((c0, c1), free coefficients (30 digits), P, Q) of the Remez fits: c0, c1 Taylor",
             "             coefficients matched at t = 0 and t = 1 (rational.end_conditions); P, Q exact",
             "             t-form coefficients with the pivots re-derived (rational.law_from_free)",
             "CERTIFIED    (signed max relative error on [0, ∞), k where it occurs), 20 digits: measured (a",
             "             dense grid, the extrema refined by a root finder), not proved",
             "PROVED       (lo, hi, k-intervals): lo ≤ max |relative error| on [0, ∞] ≤ hi, enclosed by ball",
             "             arithmetic (contensou_sym.proofs.ladders; 14 digits, rounded outward), and the",
             "             k-intervals whose union holds every maximiser (8 digits, outward)",
             '"""', ""]
    for key in DATA_TABLES:
        lines.append(f"{key} = {{")
        for kk, vv in data.get(key, {}).items():
            lines.append(f"    {kk!r}: {tuple(vv)!r},")
        lines.append("}")
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


def committed_ladder_data_source() -> str:
    """Text of :mod:`contensou_sym._ladder_data` for the data it holds (its canonical form).

    >>> committed_ladder_data_source() == DATA_PATH.read_text(encoding="utf-8")
    True
    """

    return ladder_data_source({key: getattr(_ladder_data, key, {}) for key in DATA_TABLES})


def write_ladder_data(data: dict) -> None:
    """Write :mod:`contensou_sym._ladder_data`.

    Rewrites the committed file: shown, not run.

    >>> write_ladder_data({key: getattr(_ladder_data, key) for key in DATA_TABLES})   # doctest: +SKIP
    """
    DATA_PATH.write_text(ladder_data_source(data), encoding="utf-8")


def ladder_data_problems(dps: int = 40) -> list[str]:
    """Re-certify the committed ladder without refitting it; the list of what does not hold.

    For each minimax law the exact P, Q are re-derived from its free coefficients
    (:func:`law_from_free`).  For every law the certified maximum is re-computed where it was
    found: at an interior k the relative error e(k) must equal the committed value and one Newton
    step on e'(k) = 0 must return the committed k (both to 18 digits), at k = 0 or ∞ the committed
    value must be the exact end value.  A changed digit of any coefficient or certificate fails.
    The proved enclosure of each law (``PROVED``) must be consistent with its measured maximum
    (:func:`proved_row_problems`).

    Twenty seconds of mpmath: shown, not run.

    >>> ladder_data_problems()                     # doctest: +SKIP
    []
    """

    problems = []
    for key, (conds, free, num, den) in _ladder_data.MINIMAX.items():
        name, n = key.split(":")
        law = law_from_free((name, int(n), *conds), free)
        committed = tuple(sp.sympify(c) for c in (*num, *den))
        if len(committed) != len(law.num + law.den) or \
                not all(is_zero(a - b) for a, b in zip(law.num + law.den, committed)):
            problems.append(f"MINIMAX[{key!r}]: P, Q differ from those of its free coefficients")
    for name in QUANTITY_NAMES:
        for law in ladder(name):
            key = f"{name}:{law.family}:{law.n}"
            if key not in _ladder_data.CERTIFIED:
                problems.append(f"CERTIFIED[{key!r}] missing")
                continue
            val_s, k_s = _ladder_data.CERTIFIED[key]
            problems += proved_row_problems(f"PROVED[{key!r}]", getattr(_ladder_data, "PROVED", {}).get(key),
                                            val_s, k_s)
            err, derr = pade.error_callables(law.expr(), name, "rel")
            with mpmath.workdps(dps):
                val, kk = mpmath.mpf(val_s), mpmath.mpf(k_s)
                close = lambda a, b: abs(a - b) <= mpmath.mpf(10) ** -18 * max(abs(b), mpmath.mpf(10) ** -30)  # noqa: E731
                if kk == 0 or mpmath.isinf(kk):
                    ends = pade.end_values(law.expr(), name, "rel")
                    found = mpmath.mpf(sp.N(ends[0] if kk == 0 else ends[1], dps))
                    if not close(found, val):
                        problems.append(f"CERTIFIED[{key!r}]: e({k_s}) = {mpmath.nstr(found, 20)}, committed {val_s}")
                    continue
                found = err(kk, dps)
                h = kk * mpmath.mpf(10) ** -12  # e'' by a central difference, 30 digits beyond dps
                d2 = (derr(kk + h, dps + 30) - derr(kk - h, dps + 30)) / (2 * h)
                k_newton = kk - derr(kk, dps + 30) / d2
                if not close(found, val):
                    problems.append(f"CERTIFIED[{key!r}]: e({k_s}) = {mpmath.nstr(found, 20)}, committed {val_s}")
                if not close(k_newton, kk):
                    problems.append(f"CERTIFIED[{key!r}]: e' vanishes at k = {mpmath.nstr(k_newton, 20)}, committed {k_s}")
    return problems


#: the relative width every committed enclosure must have at most (the proofs reach 1e−10)
PROVED_WIDTH = Fraction(1, 10**9)


def proved_row_problems(label: str, row, value: str, k_value: str) -> list[str]:
    """The consistency of a committed enclosure (lo, hi, k-intervals) with the law's measured
    maximum ``value`` at ``k_value``: 0 < lo ≤ hi, hi − lo ≤ 1e−9·hi, |value| ∈ [lo, hi] (a sampled
    value cannot exceed the maximum; below lo the sampling missed the peak), and ``k_value`` in one
    of the k-intervals.  (:mod:`contensou_sym.proofs.ladders` proves the enclosures themselves.)

    The fit (1.4): measured maximum −0.39140025393449… at k = 0.90591850038… (mpmath: the root of
    the derivative of its relative error), inside its proved row:

    >>> row = _ladder_data.PROVED["force:pade:1"]
    >>> row
    ('0.39140025393443', '0.39140025394123', (('0.90590667', '0.90592957'),))
    >>> proved_row_problems("PROVED['force:pade:1']", row, *_ladder_data.CERTIFIED["force:pade:1"])
    []
    >>> for problem in proved_row_problems("row", row, "0.5", "0.9059"):
    ...     print(problem)
    row: the measured maximum 0.5 is outside the proved [0.39140025393443, 0.39140025394123]
    row: the measured argmax k = 0.9059 is in none of the proved k-intervals
    """
    if row is None:
        return [f"{label} missing (run python -m contensou_sym.proofs.ladders)"]
    lo, hi, ks = Fraction(row[0]), Fraction(row[1]), row[2]
    out = []
    if not 0 < lo <= hi or hi - lo > PROVED_WIDTH * hi:
        out.append(f"{label}: [{row[0]}, {row[1]}] is not an enclosure of relative width <= 1e-9")
    v = abs(Fraction(value))
    slack = Fraction(1, 10**18) * v  # the measured value has 20 digits
    if not lo - slack <= v <= hi + slack:
        out.append(f"{label}: the measured maximum {value} is outside the proved [{row[0]}, {row[1]}]")
    kv = Fraction(k_value) if k_value not in ("inf", "+inf") else None
    def holds(kl, kh):
        if kv is None:
            return kh == "inf"
        return Fraction(kl) * (1 - Fraction(1, 10**15)) <= kv and (kh == "inf" or kv <= Fraction(kh) * (1 + Fraction(1, 10**15)))
    if not any(holds(kl, kh) for kl, kh in ks):
        out.append(f"{label}: the measured argmax k = {k_value} is in none of the proved k-intervals")
    return out


# ================================================================ numeric code ==================

def _horner_src(n: int, table: str, var: str) -> str:
    """c0 + v*(c1 + v*(… + v*c_{n−1})) with c_j the entry j of the coefficient table ``table``.

    >>> _horner_src(3, "P", "t")
    'P[0] + t * (P[1] + t * (P[2]))'
    """
    out = f"{table}[{n - 1}]"
    for j in range(n - 2, -1, -1):
        out = f"{table}[{j}] + {var} * ({out})"
    return out


def table_names(key: str) -> tuple[str, str]:
    """The coefficient tables (numerator P, denominator Q) of the ladder law ``key``.

    >>> table_names("force:pade:3")
    ('FORCE_PADE_3_P', 'FORCE_PADE_3_Q')
    """
    stem = key.replace(":", "_").upper()
    return f"{stem}_P", f"{stem}_Q"


def _kernel_src(key: str, name: str, num: Sequence[float], den: Sequence[float]) -> list[str]:
    """A numba-compilable loop (Horner from the law's coefficient tables, one division for t) and
    its NumPy twin, named after the law's key."""
    fname = key.replace(":", "_")
    tp, tq = table_names(key)
    P, Q = _horner_src(len(num), tp, "t"), _horner_src(len(den), tq, "t")
    if name == "force":  # t = k/(1 + k) with full relative accuracy; min() sends k = inf to t = 1
        t_loop = ["        xc = min(x, 1e300)", "        t = xc / (1.0 + xc)", "        w = t"]
        t_arr = ["    kc = np.minimum(k, 1e300)", "    t = kc / (1.0 + kc)", "    w = t"]
    else:  # w = 1 − t = 1/(1 + k) exactly 0 at k = inf; t needs only absolute accuracy
        t_loop = ["        w = 1.0 / (1.0 + x)", "        t = 1.0 - w"]
        t_arr = ["    w = 1.0 / (1.0 + k)", "    t = 1.0 - w"]
    # F ≤ 1 holds exactly for the law; min(·, 1) keeps it through the last rounding
    val = f"w * ({P}) / ({Q})"
    loop_val, arr_val = (f"min({val}, 1.0)", f"np.minimum({val}, 1.0)") if name == "force" else (val, val)
    return ["", "", "@jit", f"def {fname}_loop(k, out):  # pragma: no cover - compiled",
            "    bad = 0", "    for i in range(k.size):", "        x = k[i]",
            "        if not x >= 0.0:", "            bad += 1", *t_loop,
            f"        out[i] = {loop_val}", "    return bad", "", "",
            f"def {fname}_array(k):", *t_arr, f"    return {arr_val}"]


_U = Fraction(1, 2**53)  # the unit roundoff of binary64


def _abs_poly(c: Sequence[Fraction], t: Fraction, derivative: bool = False) -> Fraction:
    """Σ |c_j| t^j, or Σ j |c_j| t^(j−1): increasing in t ≥ 0."""
    if derivative:
        return sum((j * abs(cj) * t ** (j - 1) for j, cj in enumerate(c) if j), Fraction(0))
    return sum((abs(cj) * t**j for j, cj in enumerate(c)), Fraction(0))


def _poly_value(c: Sequence[Fraction], t: Fraction) -> Fraction:
    return sum((cj * t**j for j, cj in enumerate(c)), Fraction(0))


class _LowerBound:
    """Lower bounds of |P| on subintervals of [0, 1], exact: from the ends and the critical points
    of P, each isolated by SymPy in a rational interval of width ≤ 2^−60 over which P moves by at
    most max|P'|·2^−60."""

    def __init__(self, c: Sequence[Fraction]) -> None:
        self.c = list(c)
        x = sp.Symbol("x")
        poly = sp.Poly([sp.Rational(cj.numerator, cj.denominator) for cj in reversed(self.c)], x, domain="QQ")
        crit = poly.diff(x)
        iso = crit.intervals(eps=sp.Rational(1, 2**60), inf=0, sup=1) if crit.degree() > 0 else []
        slack = _abs_poly(self.c, Fraction(1), derivative=True)
        self.critical = []
        for (r1, r2), _ in iso:
            f1, f2 = (Fraction(int(r.p), int(r.q)) for r in (r1, r2))
            self.critical.append((f1, f2, min(abs(_poly_value(self.c, f1)), abs(_poly_value(self.c, f2)))
                                  - slack * (f2 - f1)))

    def on(self, a: Fraction, b: Fraction) -> Fraction:
        """min |P| on [a, b] from below (the sign of P is constant there when the result is > 0)."""
        pa, pb = _poly_value(self.c, a), _poly_value(self.c, b)
        if (pa > 0) != (pb > 0):
            return Fraction(0)
        out = min(abs(pa), abs(pb))
        for r1, r2, low in self.critical:
            if r2 >= a and r1 <= b:
                out = min(out, low)
        return out


def kernel_rounding_bound(name: str, num: Sequence[float], den: Sequence[float]) -> float:
    """A proved bound on the relative rounding error of the float64 kernel of :func:`_kernel_src`
    against the law with the exact coefficients, over every k ∈ [0, ∞] whose result is normal.

    With u = 2^−53, A(t) = Σ |c_j| t^j, D(t) = Σ j |c_j| t^(j−1), d the degree and cond = A/|P|
    (likewise Q), the standard model fl(a ∘ b) = (a ∘ b)(1 + δ), |δ| ≤ u, gives to first order:

    * force, t = k/(1 + k) (two roundings: t̂ = t(1 + θ), |θ| ≤ 2u): P at t̂ differs from P at t
      by ≤ D t 2u ≤ 2d u A; Horner (Higham, Thm 5.1) adds 2d u A, the coefficients' own rounding
      u A; with w = t̂ and the last product and quotient,
          e ≤ u (4 + (4d_P + 1) cond_P + (4d_Q + 1) cond_Q);
    * moment, w = 1/(1 + k) (ŵ = w(1 + θ)), t = 1 − ŵ (|t̂ − t| ≤ 2u w + u t, so P moves by
      ≤ u (2 D + d A)), Horner and coefficients as above:
          e ≤ u (4 + ((3d_P + 1) A_P + 2 D_P)/|P| + ((3d_Q + 1) A_Q + 2 D_Q)/|Q|).

    min(·, 1) of the force only brings it nearer the law (F ≤ 1), the clip of k at 1e300 moves t
    by < 1e−300.  The supremum over t ∈ [0, 1] is bounded in exact rational arithmetic on 128
    equal intervals [a, b]: the numerators (increasing in t) at b + 2^−40 (t̂ may pass t by a few
    u), the denominators by :class:`_LowerBound` less the coefficients' rounding u A(b).  The
    result is multiplied by 1 + 2^−20 (the higher-order terms are below 2^−20 of it) and rounded
    up.  Where the result is subnormal its rounding is absolute (the spacing 2^−1074), not covered.

    For P = Q = 1 (F = t, M = 1 − t: d = 0, cond = 1) both bounds are u (4 + 1 + 1) = 6u, times
    1 + 2^−20:

    >>> bound = kernel_rounding_bound("force", (1.0,), (1.0,))
    >>> Fraction(bound) >= 6 * _U * (1 + Fraction(1, 2**20)), f"{bound / float(_U):.8f}"
    (True, '6.00000572')
    >>> kernel_rounding_bound("moment", (1.0,), (1.0,)) == bound
    True
    """
    P = [Fraction(c) for c in num]
    Q = [Fraction(c) for c in den]
    lower = (_LowerBound(P), _LowerBound(Q))
    force = name == "force"
    worst = Fraction(0)
    n = 128
    for j in range(n):
        a, b = Fraction(j, n), Fraction(j + 1, n)
        top = min(Fraction(1), b + Fraction(1, 2**40))
        total = Fraction(4)
        for c, low in zip((P, Q), lower):
            d = len(c) - 1
            L = low.on(a, b) - _U * _abs_poly(c, b)
            if L <= 0:
                raise DerivationError(f"kernel_rounding_bound: {name} {num}/{den} may vanish on t ∈ "
                                      f"[{float(a)}, {float(b)}]")
            if force:
                total += (4 * d + 1) * _abs_poly(c, top) / L
            else:
                total += ((3 * d + 1) * _abs_poly(c, top) + 2 * _abs_poly(c, top, derivative=True)) / L
        worst = max(worst, _U * total)
    bound = worst * (1 + Fraction(1, 2**20))
    out = float(bound)
    return out if Fraction(out) >= bound else math.nextafter(out, math.inf)


def float_up(x: Fraction) -> float:
    """The least float64 ≥ x.

    >>> float_up(Fraction(1, 3)), float(Fraction(1, 3)) < Fraction(1, 3), float_up(Fraction(1, 2))
    (0.33333333333333337, True, 0.5)
    """
    out = float(x)
    return out if Fraction(out) >= x else math.nextafter(out, math.inf)


def numeric_source() -> str:
    """Source of ``numeric/_laws_generated.py``: for every ladder law a kernel with the float64
    t-form coefficients as literals (numba loop and NumPy twin), its certified error and the
    proved rounding bound of the kernel (:func:`kernel_rounding_bound`, times 1 + max_rel: a bound
    on the error that the rounding adds to max_rel against the exact law) (consumer:
    :mod:`contensou_sym.numeric.laws`, NumPy only).  Registered with :mod:`contensou_sym.codegen`
    (``contensou-sym regenerate``).

    What ``contensou-sym regenerate --check`` compares with the committed file (seconds: shown,
    not run):

    >>> numeric_source() == NUMERIC_PATH.read_text(encoding="utf-8")      # doctest: +SKIP
    True
    """


    head = ['"""Generated from contensou_sym.generate._ladder_data by contensou_sym.generate.ladder_laws.numeric_source(); do not edit.',
            "",
            "LAWS rows: (key, name, quantity, n, num, den, max_rel, k_at_max, float64_rel, proved); the kernel of",
            "a law is <key with ':' -> '_'>_loop / _array: F = t·P(t)/Q(t), M = (1 − t)·P(t)/Q(t), t = k/(1 + k),",
            "P = num, Q = den (increasing powers); its values are within max_rel + float64_rel of the exact",
            "law (relative; where a value is subnormal, within that plus 2^-1074).  max_rel is the upper end of",
            "the ball-arithmetic enclosure of the law's max relative error (PROVED), rounded up; k_at_max the",
            "measured argmax; proved: max_rel is a proved bound (float64_rel is one too: kernel_rounding_bound).",
            '"""', "", "import numpy as np", "", "from ._kernels import jit", ""]
    laws = ["LAWS = ("]
    body = []
    for name in QUANTITY_NAMES:
        for law in ladder(name):
            key = f"{name}:{law.family}:{law.n}"
            _val, kmax = _ladder_data.CERTIFIED[key]
            if key not in getattr(_ladder_data, "PROVED", {}):
                raise DerivationError(f"{key}: no proved bound (run python -m contensou_sym.proofs.ladders)")
            num = tuple(float(sp.N(c, 30)) for c in law.num)
            den = tuple(float(sp.N(c, 30)) for c in law.den)
            err = float_up(Fraction(_ladder_data.PROVED[key][1]))
            rounding = Fraction(kernel_rounding_bound(name, num, den)) * (1 + Fraction(err) + _U)
            f64 = float(rounding)
            f64 = f64 if Fraction(f64) >= rounding else math.nextafter(f64, math.inf)
            tp, tq = table_names(key)
            head += table_lines({tp: num, tq: den}, {tp: f"{law.name} law of the {name}: numerator P, increasing powers of t",
                                                     tq: f"{law.name} law of the {name}: denominator Q, increasing powers of t"})
            laws.append(f"    ({key!r}, {law.name!r}, {name!r}, {law.n}, {tp}, {tq}, "
                        f"{err!r}, {float(kmax)!r}, {f64!r}, True),")
            body += _kernel_src(key, name, num, den)
    laws += [")"]
    return "\n".join(head + [""] + laws + body) + "\n"


NUMERIC_PATH = Path(__file__).resolve().parents[1] / "numeric" / "_laws_generated.py"


def write_numeric() -> None:
    NUMERIC_PATH.write_text(numeric_source(), encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    """``python -m contensou_sym.generate.ladder_laws [--max-degree N]``: refit, certify, write both files."""
    import argparse

    ap = argparse.ArgumentParser(description=main.__doc__)
    ap.add_argument("--max-degree", type=int, default=MAX_DEGREE)
    ap.add_argument("--numeric-only", action="store_true", help="only rewrite numeric/_laws_generated.py")
    args = ap.parse_args(argv)
    if not args.numeric_only:
        write_ladder_data(fit_all(args.max_degree))  # new laws: no PROVED table yet
        print("refitted; now run `python -m contensou_sym.proofs.ladders` (the proved bounds), then "
              "`contensou-sym regenerate` (the kernels)")
        return 0
    write_numeric()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
