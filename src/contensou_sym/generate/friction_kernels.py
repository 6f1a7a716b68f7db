"""The exact Hertz law in float64, built like a libm: two pieces, one polynomial each, an error budget.

For each quantity q ∈ {F, M, M_h} (:func:`pieces`):

* ``k ≤ 1``: the exact polynomial, c·k^j·E(v) with E in Horner form in v = k² or 1 − k²
  (:func:`contensou_sym.generate.stable_forms.inner_form`, proved equal to the branch); where that
  at least halves its a-priori bound (:data:`COMPENSATION_GAIN`: the moments, E of degree 2) it is
  K_0 + K_1 v + K_2 v² with v = vh + vl and the head K_0 + K_1·vh exact (error-free products and
  sums, :func:`_compensated`; :func:`~.stable_forms.compensated_rewrite_holds` proves the rewrite);
* ``k > 1``: with S = sqrt((k − 1)(k + 1)), d = (2k + S)/4 and s = 1 − t = 0.5/((k + S)·d), t =
  3S/(2k + S) ∈ (0, 1] (:mod:`contensou_sym.derive.hertz_fits`: the Möbius variable in which the
  branch is analytic on [0, 1] with its singularities at t = ±3),

      F = min(P_F(t), 1),    M = (P_M(t)/4)/d,    M_h = P_G(t)·k,

  each P a minimax polynomial in z = t − 1/2 with float64 coefficients (the constant one as a
  pair c0_hi + c0_lo), evaluated as E(z²) + z·O(z²) (two Horner chains); for the moments P =
  c0_hi + R and the term in c0_hi is exact (:func:`compensated_outer`).  Beyond K_BIG = 2^32 the
  kernel takes t = 1 and d = 3k/4 (S = k there to 2^-65), so nothing overflows up to the largest
  float and k = inf gives F = 1, M = 0, M_h = inf.

The budget of every piece, stated in the generated file's header (:func:`accuracy_table`):

* model error: the maximum of |P/Ĥ − 1| over t ∈ [0, 1] with the float64 coefficients as exact
  numbers, located at 50 digits (:func:`contensou_sym.derive.minimax.located_maximum`), required
  ≤ 2⁻⁵⁵ (a quarter ulp of any value); committed in ``_friction_kernel_data.py`` and located again
  by :func:`data_problems`;
* evaluation error: an a-priori bound of the float64 program against the same program in exact
  arithmetic, over every float k of the piece (:mod:`.rounding`, on a cover of k by boxes; the
  compensated parts by :func:`compensated_bound` and :func:`_compensated_output_bound`, the
  rounded parts inside them by :mod:`.rounding`), in ulps (relative bound · 2⁵³);
* measured: peak and rms ulp error of the kernel (its NumPy twin, run by the builder: basic
  operations only, so the same on every IEEE-754 machine) against the closed forms at 40 digits on
  machine-independent sample points (:func:`sample_points`).

Both paths run the same operations: the numba loops (branch-free, so they vectorise; no fma
contraction) and the NumPy twins (each piece on its own k, in blocks) give the same numbers bit
for bit, and so does the C export (:mod:`.c_export`), printed from the same
:class:`~.straight_line.Program` objects.  ``python -m contensou_sym.generate.friction_kernels``
refits (Remez, about 10 s) and writes both files.
"""

from __future__ import annotations

import math
import types
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from pathlib import Path
from typing import Sequence

import mpmath
import sympy as sp

from ..derive import contact, hertz_fits, pade
from ..derive.calculus import DerivationError, is_zero
from ..derive.closed_forms import law_value
from ..derive.minimax import located_maximum, rounded
from ..derive.symbols import k as K
from . import _friction_kernel_data, stable_forms
from .rounding import Bound, Interval, RoundingError, U, add_up, analyse, div_up, down, mul_up, slopes, up
from .straight_line import (Const, Node, Program, Var, lift, array_lines, coefficient_table, horner, horner2,
                            maximum, minimum, product_error, scalar_lines, specialize, sqrt, table_lines, tables,
                            where)

__all__ = ["QUANTITIES", "DEGREES", "MODEL_TOL", "K_BIG", "COMPENSATION_GAIN", "FUNCTIONS", "Piece", "pieces",
           "inner_program", "outer_program", "plain_inner", "coefficients", "fit_data", "data_source", "committed_data_source",
           "data_problems", "evaluation_bound", "poly_nodes", "poly_value_float", "floats_between", "ulps",
           "exact_coeffs", "twin_module", "ulp_error", "compensated_bound", "sample_points", "measured", "accuracy_table",
           "numeric_source", "main"]

QUANTITIES = contact.QUANTITIES
DEGREES = {"force": 17, "moment": 16, "moment_about_ic": 17}  # the least with model error ≤ MODEL_TOL
MODEL_TOL = Fraction(1, 2**55)
K_BIG = 2.0**32
COMPENSATION_GAIN = 2  # an inner piece is compensated where that divides its a-priori bound by this much
TAGS = {"force": "f", "moment": "m", "moment_about_ic": "h"}
_QUANTITY_OF_TAG = {tag: name for name, tag in TAGS.items()}
DMAX = float.fromhex("0x1.fffffffffffffp+1023")

# (public name, quantities, docstring)
FUNCTIONS = (
    ("force", ("force",), "F/(Nf), eq. (1.3)"),
    ("moment", ("moment",), "M/(Nf eps) about the contact centre, eq. (1.5)"),
    ("moment_about_ic", ("moment_about_ic",), "M_h/(Nf eps) about the instantaneous centre"),
    ("friction", ("force", "moment"), "(F/(Nf), M/(Nf eps)) sharing the common work"),
)

DATA_PATH = Path(__file__).with_name("_friction_kernel_data.py")
NUMERIC_PATH = Path(__file__).resolve().parents[1] / "numeric" / "_friction_generated.py"


# ================================================================ the committed fits ============

def _target(name: str):
    return lambda t, dps: hertz_fits.target_value(name, t, dps)


def exact_coeffs(c: tuple[float, ...]) -> list[Fraction]:
    """The polynomial the kernel evaluates, in exact rationals: c0_hi + c0_lo, c_1, …

    >>> exact_coeffs((1.0, 2.0**-60, 0.5, -0.25))              # 1 + 2^-60: the pair, to 61 bits
    [Fraction(1152921504606846977, 1152921504606846976), Fraction(1, 2), Fraction(-1, 4)]
    """
    return [Fraction(c[0]) + Fraction(c[1])] + [Fraction(x) for x in c[2:]]


def _mp(c: list[Fraction]) -> list[mpmath.mpf]:
    return [mpmath.mpf(x.numerator) / x.denominator for x in c]


def _certificate(name: str, c: tuple[float, ...]) -> tuple[str, str]:
    with mpmath.workdps(60):
        p = _mp(exact_coeffs(c))
        return located_maximum(_target(name), p, hertz_fits.CENTRE, 0, 1)


def fit_data(degrees: dict | None = None) -> dict:
    """{name: (degree, (c0_hi, c0_lo, c_1, …, c_d), (signed located max of P/Ĥ − 1, t there))}:
    the Remez fit, its coefficients rounded once (the constant one to two floats), the maximum of
    the rounded polynomial's error located.

    Remez at 50 digits, about ten seconds: shown, not run.  The refit gives the committed data
    digit for digit:

    >>> fit_data() == _friction_kernel_data.FITS                     # doctest: +SKIP
    True
    """
    out = {}
    for name in QUANTITIES:
        d = (degrees or DEGREES)[name]
        p, _ = hertz_fits.fit(name, d)
        rest = rounded(p[1:])
        with mpmath.workdps(60):
            hi = float(p[0])
            lo = float(p[0] - mpmath.mpf(hi))
        c = (hi, lo, *rest)
        out[name] = (d, c, _certificate(name, c))
    return out


def data_source(data: dict) -> str:
    """Text of :mod:`._friction_kernel_data`.

    The force's fit: degree 17, the constant as the pair c0_hi + c0_lo, and the located maximum
    of P/Ĥ − 1, −8.95e-18 (0.08 ulp) at t = 0 (k = 1):

    >>> text = data_source({"force": _friction_kernel_data.FITS["force"]})
    >>> print(text[text.index("FITS = {"):].strip())
    FITS = {
        'force': (17, (0.9056051708131474, 6.698288705432075e-18, ...),
            ('-8.9519293619614308209e-18', '0.0')),
    }
    """
    lines = ['"""The committed fits of the exact Hertz kernels on k > 1 (generated: '
             '``python -m contensou_sym.generate.friction_kernels``; do not edit).',
             "",
             "FITS  {quantity: (degree, (c0_hi, c0_lo, c_1 … c_d) float64 coefficients of P in z = t - 1/2,",
             "      (signed located max of P/H - 1 over t in [0, 1], t where it occurs) (20 digits))}",
             '"""', "", "FITS = {"]
    for name, (d, c, cert) in data.items():
        lines.append(f"    {name!r}: ({d}, {tuple(c)!r},")
        lines.append(f"        {tuple(cert)!r}),")
    lines += ["}", ""]
    return "\n".join(lines)


def committed_data_source() -> str:
    """Text of :mod:`._friction_kernel_data` for the data it holds (its canonical form).

    >>> committed_data_source() == DATA_PATH.read_text(encoding="utf-8")
    True
    """
    return data_source(_friction_kernel_data.FITS)


def coefficients(name: str) -> tuple[float, ...]:
    """(c0_hi, c0_lo, c_1, …, c_d) of the committed P_q.

    >>> c = coefficients("force")
    >>> len(c) == DEGREES["force"] + 2                  # c0_hi, c0_lo, c_1 … c_17
    True
    >>> abs(c[1]) <= math.ulp(c[0]) / 2                 # the pair holds c_0 to about 106 bits
    True
    """
    return tuple(_friction_kernel_data.FITS[name][1])


def table_name(name: str, piece: str) -> str:
    """The coefficient table of a piece: ``HERTZ_P_<QUANTITY>`` (k > 1: c0_hi, c0_lo, c_1, …, c_d of
    P_q), ``HERTZ_C_<QUANTITY>`` (k ≤ 1 plainly: the constant c of c·k^j·E(v)),
    ``HERTZ_K_<QUANTITY>`` (k ≤ 1 compensated: :func:`inner_constants`) or ``HERTZ_R_<QUANTITY>``
    (k > 1, the moment: 4/c0_hi, :func:`compensated_outer`).

    >>> table_name("moment_about_ic", "outer"), table_name("force", "plain"), table_name("moment", "compensated")
    ('HERTZ_P_MOMENT_ABOUT_IC', 'HERTZ_C_FORCE', 'HERTZ_K_MOMENT')
    """
    return f"HERTZ_{dict(outer='P', plain='C', compensated='K', reciprocal='R')[piece]}_{name.upper()}"


def table_notes() -> dict[str, str]:
    """One comment line per coefficient table, above it in the generated files.

    >>> table_notes()["HERTZ_P_FORCE"]
    'force, k > 1: P(z) = sum c_j z^j, z = t - 1/2, degree 17; entries c0_hi, c0_lo, c_1, ..., c_17'
    """
    out = {}
    for name in QUANTITIES:
        d = DEGREES[name]
        out[table_name(name, "outer")] = (f"{name}, k > 1: P(z) = sum c_j z^j, z = t - 1/2, degree {d}; "
                                          f"entries c0_hi, c0_lo, c_1, ..., c_{d}")
        form = stable_forms.inner_form(name)
        out[table_name(name, "plain")] = f"{name}, k <= 1: c = {form.const} of c k^{form.j} E(v)"
        if stable_forms.has_compensated_form(name):
            out[table_name(name, "compensated")] = (f"{name}, k <= 1: c E(v) = K_0 + K_1 v + K_2 v^2, K_i = c e_i, "
                                                    f"c = {form.const}; entries K_0 hi, lo, K_1 hi, lo, K_2")
    out[table_name("moment", "reciprocal")] = "moment, k > 1: 4/c0_hi rounded (q 4/c0_hi is 1/d to a few ulps)"
    return out


def data_problems() -> list[str]:
    """Re-check the committed fits without refitting: the maximum of each rounded polynomial's
    error located again at 50 digits must be the committed one (15 digits) and ≤ 2⁻⁵⁵, and the
    kernel's float64 P at t = 1 must give the end value of F and M_h/k, 1.0 exactly (F(∞) = 1, and
    M_h = P·k does not overflow at the largest float).

    Six seconds of mpmath: shown, not run (``contensou-sym regenerate --check`` runs it).

    >>> data_problems()                                 # doctest: +SKIP
    []

    The committed maxima themselves are below the tolerance 2⁻⁵⁵:

    >>> all(abs(Fraction(val)) <= MODEL_TOL for _, _, (val, _) in _friction_kernel_data.FITS.values())
    True
    """
    problems = []
    for name, (d, c, (val_s, t_s)) in _friction_kernel_data.FITS.items():
        if len(c) != d + 2:
            problems.append(f"FITS[{name!r}]: {len(c)} coefficients for degree {d}")
            continue
        val, t_at = _certificate(name, tuple(c))
        if abs(mpmath.mpf(val) - mpmath.mpf(val_s)) > mpmath.mpf(10) ** -15 * abs(mpmath.mpf(val_s)):
            problems.append(f"FITS[{name!r}]: located max {val} at t = {t_at}, committed {val_s} at {t_s}")
        if abs(Fraction(val)) > MODEL_TOL:
            problems.append(f"FITS[{name!r}]: model error {val} > 2^-55")
        end = poly_value_float(tuple(c), 1.0)
        want = float(hertz_fits.end_value(name))
        if name != "moment" and end != want:
            problems.append(f"FITS[{name!r}]: the kernel's P(1) = {end!r}, not {want!r}")
    return problems


# ================================================================ the programs ==================

def poly_nodes(c: tuple, z: Node, w: Node) -> Node:
    """c0_hi + ((c0_lo + w·E1(w)) + z·O(w)): P(z) = Σ c_j z^j with E1 = Σ c_{2i+2} w^i and
    O = Σ c_{2i+1} w^i, w = z² (a coefficient is a float or a node).

    P(z) = 1 + 2z + 3z² + 4z³, the constant as the pair 1 + 0:

    >>> from contensou_sym.generate.straight_line import scalar_expr
    >>> print(scalar_expr(poly_nodes((1.0, 0.0, 2.0, 3.0, 4.0), Var("z"), Var("w"))))
    1.0 + ((0.0 + (w * 3.0)) + (z * (2.0 + (w * 4.0))))
    """
    return lift(c[0]) + poly_tail(c, z, w)


def poly_tail(c: tuple, z: Node, w: Node) -> Node:
    """P(z) − c0_hi = (c0_lo + w·E1(w)) + z·O(w), the part of :func:`poly_nodes` after its
    leading constant (a compensated output adds c0_hi apart).

    >>> from contensou_sym.generate.straight_line import scalar_expr
    >>> print(scalar_expr(poly_tail((1.0, 0.0, 2.0, 3.0, 4.0), Var("z"), Var("w"))))
    (0.0 + (w * 3.0)) + (z * (2.0 + (w * 4.0)))
    """
    coeffs = (0.0,) + tuple(c[2:])  # c_0 = 0 here: the pair (c0_hi, c0_lo) is added apart
    _, odd = horner2(coeffs, z, w)
    e1 = horner(list(coeffs[2::2]), w) if len(coeffs) > 2 else Const(0.0)
    inner = lift(c[1]) + w * e1
    if odd is not None:
        inner = inner + z * odd
    return inner


def poly_value_float(c: tuple[float, ...], t: float) -> float:
    """:func:`poly_nodes` at t in Python floats (z = t − 1/2, w = z²: the same operations).

    P(z) = 1 + 2z + 3z² + 4z³ at t = 1 (z = 1/2): 1 + 1 + 3/4 + 1/2, exact in floats:

    >>> poly_value_float((1.0, 0.0, 2.0, 3.0, 4.0), 1.0)
    3.25

    The committed P at t = 1 (k = ∞): F = P_F = 1 and M_h/k = P_G = 1 exactly, and P_M = 3/5
    (M = P_M/(2k + S) ~ 1/(5k)); at t = 0 (k = 1) P_F is F(1) = 9π/32 correctly rounded:

    >>> [poly_value_float(coefficients(name), 1.0) for name in QUANTITIES]
    [1.0, 0.6, 1.0]
    >>> with mpmath.workdps(30):
    ...     poly_value_float(coefficients("force"), 0.0) == float(9 * mpmath.pi / 32)
    True
    """
    z = t - 0.5
    w = z * z
    even = list(c[3::2])      # c_2, c_4, …
    odd = list(c[2::2])       # c_1, c_3, …
    e1 = even[-1] if even else 0.0
    for x in reversed(even[:-1]):
        e1 = x + w * e1
    a = c[1] + w * e1
    if odd:
        o = odd[-1]
        for x in reversed(odd[:-1]):
            o = x + w * o
        a = a + z * o
    return c[0] + a


def outer_prefix() -> list[tuple[str, Node]]:
    """kc = min(max(k, 1), K_BIG); S = sqrt((kc − 1)(kc + 1)); d = (2k + S)/4 (3k/4 beyond K_BIG,
    where S = k to 2⁻⁶⁵: no overflow up to the largest float); s = 1 − t = 2/((k + S)(2k + S))
    = 0.5/((k + S)·d) (k² − S² = 1), 0 beyond K_BIG; z = t − 1/2 = 1/2 − s, w = z².  The form
    1 − t keeps the relative accuracy of s as t → 1, where t itself would lose it."""
    k = Var("k")
    kc, S, d, s, z = (Var(n) for n in ("kc", "S", "d", "s", "z"))
    big = k > K_BIG
    return [("kc", minimum(maximum(k, 1.0), K_BIG)),
            ("S", sqrt((kc - 1.0) * (kc + 1.0))),
            ("d", where(big, 0.75 * k, 0.5 * kc + 0.25 * S)),
            ("s", where(big, 0.0, 0.5 / ((kc + S) * d))),
            ("z", 0.5 - s),
            ("w", z * z)]


def outer_value(name: str) -> list[tuple[str, Node]]:
    """P_q(t) and the value (output ``b<tag>``): F = min(P, 1); the moments with P = c0_hi + R and
    the leading term c0_hi exact (:func:`compensated_outer`), beyond K_BIG M = (P/4)/d and M_h = P·k."""
    tag = TAGS[name]
    c = coefficient_table(table_name(name, "outer"), coefficients(name))
    if name == "force":
        return [(f"p{tag}", poly_nodes(c, Var("z"), Var("w"))), (f"b{tag}", minimum(Var(f"p{tag}"), 1.0))]
    R = Var(f"r{tag}")
    body = [(R.name, poly_tail(c, Var("z"), Var("w")))]
    value, stmts = compensated_outer(name, c[0], R)
    return body + stmts + [(f"b{tag}", value)]


def compensated_outer(name: str, c0: Node, R: Node) -> tuple[Node, list[tuple[str, Node]]]:
    """A moment's value for k > 1 with P = c0 + R and the leading term exact, and its statements.

    M = (P/4)/d: d = dh + dl exactly (Fast2Sum of k/2 and S/4), q = fl((c0/4)/dh), and the rest
    rem = c0/4 − q·d exactly to first order (q·dh by its product error): M = q + (rem + R/4)·(q·(4/c0)),
    q·(4/c0) ≈ 1/d, so that only q, the small correction and the last addition round.  M_h = P·k
    = c0·k + R·k: fl(c0·k) + (err(c0·k) + R·k).  Beyond K_BIG (d = 3k/4, S = k to 2⁻⁶⁵, kc = K_BIG)
    the plain forms fl(c0 + R)/4/d and fl(c0 + R)·k.
    """
    tag = TAGS[name]
    k, kc, d, S = Var("k"), Var("kc"), Var("d"), Var("S")
    big = k > K_BIG
    v = lambda n: Var(f"{tag}_{n}")  # noqa: E731
    if name == "moment_about_ic":
        return (where(big, (c0 + R) * k, v("hh") + (v("he") + R * kc)),
                [(v("hh").name, c0 * kc), (v("he").name, product_error(c0, kc))])
    (inv,) = coefficient_table(table_name(name, "reciprocal"), (4.0 / c0.value,))
    c4 = 0.25 * c0
    stmts = [(v("dl").name, ((0.5 * kc) - d) + (0.25 * S)),
             (v("q").name, c4 / d),
             (v("rem").name, ((c4 - (v("q") * d)) - product_error(v("q"), d)) - (v("q") * v("dl")))]
    return where(big, (0.25 * (c0 + R)) / d, v("q") + ((v("rem") + 0.25 * R) * (v("q") * inv))), stmts


def outer_program(names: tuple[str, ...]) -> Program:
    """The k > 1 program of ``names`` (outputs ``b<tag>``): the shared prefix k → S, d, s = 1 − t,
    z = t − 1/2, w = z² (:func:`outer_prefix`), then each quantity's P and value (:func:`outer_value`).

    >>> prog = outer_program(("force", "moment"))
    >>> prog.inputs, prog.outputs
    (('k',), ('bf', 'bm'))
    >>> lines = scalar_lines(prog.body)
    >>> for line in lines[:6] + [lines[7]] + lines[9:12]:     # the prefix, F = min(P_F, 1), M's exact head
    ...     print(line)
    kc = min(max(k, 1.0), 4294967296.0)
    S = math.sqrt((kc - 1.0) * (kc + 1.0))
    d = (0.75 * k if k > 4294967296.0 else (0.5 * kc) + (0.25 * S))
    s = (0.0 if k > 4294967296.0 else 0.5 / ((kc + S) * d))
    z = 0.5 - s
    w = z * z
    bf = min(pf, 1.0)
    m_dl = ((0.5 * kc) - d) + (0.25 * S)
    m_q = (0.25 * HERTZ_P_MOMENT[0]) / d
    m_rem = (((0.25 * HERTZ_P_MOMENT[0]) - (m_q * d)) - product_error(m_q, d)) - (m_q * m_dl)
    >>> print(lines[12].split(" else ")[1])                 # M = q + (rem + R/4)·(q·(4/c0)), R = P − c0
    m_q + ((m_rem + (0.25 * rm)) * (m_q * HERTZ_R_MOMENT[0])))

    At k = 1 the prefix gives, exactly, S = 0, s = 1 (t = 0) and z = −1/2:

    >>> env = {"math": math, "k": 1.0}
    >>> for line in lines[:6]:
    ...     exec(line, env)
    >>> env["S"], env["s"], env["z"]
    (0.0, 1.0, -0.5)
    """
    body = outer_prefix()
    for nm in names:
        body += outer_value(nm)
    return Program(("k",), tuple(body), tuple(f"b{TAGS[nm]}" for nm in names))


def _two_sum_error(a: Node, b: Node, s: str, tag: str) -> tuple[list[tuple[str, Node]], Node]:
    """Statements for a + b − fl(a + b) (Knuth's two-sum, exact), with fl(a + b) named ``s``."""
    bb = f"{tag}_bb"
    return [(bb, Var(s) - a)], (a - (Var(s) - Var(bb))) + (b - Var(bb))


def plain_inner(form: stable_forms.PolyForm, tag: str, k: Node = Var("k")) -> list[tuple[str, Node]]:
    """c·k^j·E(v) evaluated plainly: v = k² or (1 − k)(1 + k), E by Horner, the constant last (so
    that a subnormal k is not flushed by c·k first); output ``a<tag>``.

    M_h = (3π/128)(8 + 8k² − k⁴) on k ≤ 1, Horner in v = k²:

    >>> form = stable_forms.inner_form("moment_about_ic")
    >>> form.const, form.j, form.var, form.coeffs
    (3*pi/128, 0, 'k2', (8, 8, -1))
    >>> for line in scalar_lines(plain_inner(form, "h")):
    ...     print(line)
    h_v = k * k
    ah = HERTZ_C_MOMENT_ABOUT_IC[0] * (8.0 + (h_v * (8.0 + (h_v * (-1.0)))))
    """
    v = f"{tag}_v"
    vexpr = {"k2": k * k, "w_in": (1.0 - k) * (1.0 + k)}[form.var]
    E = horner([float(x) for x in form.coeffs], Var(v))
    inner = k * E if form.j == 1 else E
    if form.j not in (0, 1):
        raise DerivationError(f"inner form with k^{form.j}")
    (c,) = coefficient_table(table_name(_QUANTITY_OF_TAG[tag], "plain"), (float(sp.N(form.const, 40)),))
    return [(v, vexpr), (f"a{tag}", c * inner)]


def _split(x: sp.Expr) -> tuple[float, float]:
    """(hi, lo): x rounded to float64, and the rest rounded (hi + lo within 2⁻¹⁰⁰|x| of x)."""
    hi = float(sp.N(x, 40))
    return hi, float(sp.N(x - sp.Rational(hi), 40))


def inner_constants(name: str) -> tuple[float, ...]:
    """The table of the compensated k ≤ 1 form c·(e_0 + e_1 v + e_2 v²) of ``name``: K_0 = c·e_0 and
    K_1 = c·e_1 each as a pair (hi, lo), then K_2 = c·e_2 rounded once.

    M = (3π/128)(3 + 2v + 3v²), v = 1 − k²: K_0 = 9π/128, K_1 = 6π/128, K_2 = 9π/128:

    >>> K = inner_constants("moment")
    >>> with mpmath.workdps(40):
    ...     [bool(abs(mpmath.mpf(K[i]) + K[i + 1] - e * mpmath.pi / 128) < 2.0**-100) for i, e in ((0, 9), (2, 6))]
    [True, True]
    >>> K[4] == K[0]
    True
    """
    if not stable_forms.has_compensated_form(name):
        raise DerivationError(f"{name}: no compensated form (c k^j E(v) with j = 0 and E of degree 2)")
    form = stable_forms.inner_form(name)
    e0, e1, e2 = form.coeffs
    return (*_split(form.const * e0), *_split(form.const * e1), float(sp.N(form.const * e2, 40)))


def _exact_v(form: stable_forms.PolyForm, tag: str) -> tuple[list[tuple[str, Node]], Var, Var]:
    """Statements giving v = vh + vl exactly: v = k² as fl(k·k) + its product error, or
    v = 1 − k² as 1 − fl(k·k) with the two-sum error of that difference and the product error."""
    k = Var("k")
    ph, pl = f"{tag}_ph", f"{tag}_pl"
    body: list[tuple[str, Node]] = [(ph, k * k), (pl, product_error(k, k))]
    if form.var == "k2":
        return body, Var(ph), Var(pl)
    if form.var != "w_in":
        raise DerivationError(f"no compensation for the variable {form.var}")
    wh = f"{tag}_wh"
    body.append((wh, 1.0 - Var(ph)))
    extra, err = _two_sum_error(Const(1.0), 0.0 - Var(ph), wh, tag)
    body += extra
    body.append((f"{tag}_wl", err - Var(pl)))
    return body, Var(wh), Var(f"{tag}_wl")


#: below it the product K_1·vh may be subnormal, where the fma and Dekker's splitting need not give
#: the same (inexact) error: the error term is taken as 0 there (it is below 2⁻⁹⁰⁰·K_1 anyway)
_TINY_V = 2.0**-900


def _compensated(form: stable_forms.PolyForm, tag: str) -> list[tuple[str, Node]]:
    """c·(e_0 + e_1 v + e_2 v²) = K_0 + K_1 v + K_2 v² with v = vh + vl exactly
    (:func:`inner_constants`): the head K_0 + K_1·vh exactly (K_1·vh = ah + al by the product error,
    K_0,hi + ah = s + e by Fast2Sum, |K_0| ≥ |K_1 v|), the rest rounded,

        lo = ((K_0,lo + al) + ((K_1,hi + 2K_2·vh)·vl + K_1,lo·vh)) + K_2·(vh·vh),   value = s + (e + lo),

    so that only the small tail and the last two additions round
    (:func:`.stable_forms.compensated_rewrite_holds` proves the rewrite)."""
    body, vh, vl = _exact_v(form, tag)
    K0h, K0l, K1h, K1l, K2 = coefficient_table(table_name(_QUANTITY_OF_TAG[tag], "compensated"),
                                               inner_constants(_QUANTITY_OF_TAG[tag]))
    ah, al, s = (Var(f"{tag}_{n}") for n in ("ah", "al", "s"))
    body += [(ah.name, K1h * vh), (al.name, where(vh >= _TINY_V, product_error(K1h, vh), 0.0)),
             (s.name, K0h + ah), (f"{tag}_e", (K0h - s) + ah),
             (f"{tag}_lo", ((K0l + al) + (((K1h + (2.0 * K2) * vh) * vl) + (K1l * vh))) + (K2 * (vh * vh))),
             (f"a{tag}", s + (Var(f"{tag}_e") + Var(f"{tag}_lo")))]
    return body


@lru_cache(maxsize=None)
def _inner_choice(name: str) -> tuple[str, float, float]:
    """("plain" or "compensated", its a-priori evaluation bound in ulps, its model error in ulps:
    the rounding of the constant c of the plain form, 2⁻¹⁰⁰ relative for c_hi + c_lo).  The
    compensated form is taken where its bound is at most 1/COMPENSATION_GAIN of the plain one."""
    form = stable_forms.inner_form(name)
    if not is_zero(form.expr() - contact.branches(name)[0]):
        raise DerivationError(f"{name}: the inner form is not the k <= 1 branch")
    plain = Program(("k",), tuple(plain_inner(form, TAGS[name])), (f"a{TAGS[name]}",))
    bound = ulps(_cover_bound(plain, f"a{TAGS[name]}", _inner_cover())[0])
    comp = compensated_bound(name)
    if comp * COMPENSATION_GAIN <= bound:
        # K_2 = c·e_2 rounded once: |K_2 − c e_2| v² against V = c E(v), at the maximum of v²/E(v) on [0, 1]
        e = [sp.Integer(x) for x in form.coeffs]
        v = sp.Symbol("v", real=True)
        weight = sp.maximum(v**2 / sum(x * v**i for i, x in enumerate(e)), v, sp.Interval(0, 1))
        K2 = form.const * e[2]
        rel = abs(sp.Rational(float(sp.N(K2, 40))) - K2) / abs(form.const)
        return "compensated", comp, float(sp.N(rel * weight, 30)) * 2**53 + 2.0**-47
    c = sp.N(form.const, 40)
    model = float(abs(sp.Rational(float(c)) - c) / c) * 2**53
    return "plain", bound, model


def inner_program(names: tuple[str, ...]) -> Program:
    """The k ≤ 1 program of ``names`` (outputs ``a<tag>``): each exact polynomial, plain
    (:func:`plain_inner`) or compensated where that divides its a-priori bound by
    :data:`COMPENSATION_GAIN`.

    The force F = (3π/32)·k·(4 − k²) = c·k·(3 + v), v = 1 − k², plainly; the moment
    M = (3π/128)(3 + 2v + 3v²) = K_0 + K_1 v + K_2 v² compensated (:func:`_compensated`):
    v = m_wh + m_wl exactly, the head K_0 + K_1·vh exactly as m_s + m_e, the tail m_lo rounded:

    >>> prog = inner_program(("force", "moment"))
    >>> prog.inputs, prog.outputs
    (('k',), ('af', 'am'))
    >>> for line in scalar_lines(prog.body):
    ...     print(line)
    f_v = (1.0 - k) * (1.0 + k)
    af = HERTZ_C_FORCE[0] * (k * (3.0 + f_v))
    m_ph = k * k
    m_pl = product_error(k, k)
    m_wh = 1.0 - m_ph
    m_bb = m_wh - 1.0
    m_wl = ((1.0 - (m_wh - m_bb)) + ((0.0 - m_ph) - m_bb)) - m_pl
    m_ah = HERTZ_K_MOMENT[2] * m_wh
    m_al = (product_error(HERTZ_K_MOMENT[2], m_wh) if m_wh >= 1.1830521861667747e-271 else 0.0)
    m_s = HERTZ_K_MOMENT[0] + m_ah
    m_e = (HERTZ_K_MOMENT[0] - m_s) + m_ah
    m_lo = ((HERTZ_K_MOMENT[1] + m_al) + (((HERTZ_K_MOMENT[2] + ((2.0 * HERTZ_K_MOMENT[4]) * m_wh)) * m_wl) + (HERTZ_K_MOMENT[3] * m_wh))) + (HERTZ_K_MOMENT[4] * (m_wh * m_wh))
    am = m_s + (m_e + m_lo)

    The constants come from the piece's table (:func:`table_name`): K_0 = 9π/128 as hi + lo to 2⁻¹⁰⁰:

    >>> from contensou_sym.generate.straight_line import tables
    >>> K = tables([prog.body])["HERTZ_K_MOMENT"]
    >>> with mpmath.workdps(40):
    ...     bool(abs(mpmath.mpf(K[0]) + K[1] - 9 * mpmath.pi / 128) < 2.0**-100)
    True
    """
    body: list[tuple[str, Node]] = []
    for nm in names:
        form = stable_forms.inner_form(nm)
        kind = _inner_choice(nm)[0]
        body += (_compensated if kind == "compensated" else plain_inner)(form, TAGS[nm])
    return Program(("k",), tuple(body), tuple(f"a{TAGS[nm]}" for nm in names))


# ================================================================ the error budget ==============

def ulps(rel: float) -> float:
    """A relative bound in ulps of the value: |error| ≤ rel·|v| ≤ rel·2^53·ulp(v), rounded up (so
    that it stays a bound: one float above even where rel·2^53 is exact).

    >>> ulps(2.0**-53), ulps(0.0)
    (1.0000000000000002, 5e-324)
    """
    return up(rel * 2.0**53)


def floats_between(lo: float, hi: float, n: int) -> list[float]:
    """n + 1 floats from lo to hi, geometric (exact endpoints; fewer where they round to the same
    float), by exact arithmetic: the cover is the same on every machine.

    >>> floats_between(1.0, 2.0, 4)                                   # 2^(j/4)
    [1.0, 1.189207115002721, 1.4142135623730951, 1.681792830507429, 2.0]
    >>> floats_between(1.0, math.nextafter(1.0, 2.0), 3)                # adjacent floats: none between
    [1.0, 1.0000000000000002]
    """
    with mpmath.workdps(30):
        a, b = mpmath.log(lo), mpmath.log(hi)
        pts = [lo] + [float(mpmath.exp(a + (b - a) * i / n)) for i in range(1, n)] + [hi]
    return sorted(set(pts))


@lru_cache(maxsize=None)
def _inner_cover() -> tuple[tuple[float, float], ...]:
    """Boxes of k covering [2^-1022, 1]: geometric, cut at 1/2 (Sterbenz for 1 − k)."""
    pts = floats_between(2.0**-1022, 0.5, 200) + floats_between(0.5, 1.0, 64)[1:]
    return tuple(zip(pts[:-1], pts[1:]))


@lru_cache(maxsize=None)
def _outer_cover() -> tuple[tuple[float, float], ...]:
    """Boxes of k covering (1, K_BIG]: geometric in k − 1 up to k = 2, geometric in k beyond."""
    near = [1.0 + x for x in floats_between(2.0**-52, 1.0, 1200)]
    far = floats_between(2.0, K_BIG, 700)[1:]
    pts = near + far
    return tuple(zip(pts[:-1], pts[1:]))


def _big_cover() -> tuple[tuple[float, float], ...]:
    """Boxes of k covering (K_BIG, DMAX] by binades (K_BIG itself belongs to the cover below)."""
    pts = [math.nextafter(K_BIG, math.inf)] + [2.0**j for j in range(33, 1024)] + [DMAX]
    return tuple(zip(pts[:-1], pts[1:]))


def _cover_bound(program: Program, output: str, cover) -> tuple[float, float]:
    """(max relative bound over the boxes where the output is normal, max absolute bound in units
    of 2^-1074 where it may be subnormal)."""
    rel, sub = 0.0, 0.0
    for lo, hi in cover:
        b = analyse(program, {"k": Interval.of(lo, hi)})[output]
        if b.value.mig() >= 2.0**-1022:
            if b.rel is None:
                raise RoundingError(f"{output}: no relative bound for k in [{lo!r}, {hi!r}]")
            rel = max(rel, b.rel)
        else:
            sub = max(sub, up(b.abs * 2.0**537 * 2.0**537))
    return rel, sub


def _derivative_bound(c: tuple[float, ...]) -> Fraction:
    """max |P'| on z ∈ [−1/2, 1/2] ≤ Σ j |c_j| 2^(1−j) (exact)."""
    cs = exact_coeffs(c)
    return sum((j * abs(x) * Fraction(1, 2 ** (j - 1)) for j, x in enumerate(cs) if j), Fraction(0))


@lru_cache(maxsize=None)
def _prefix_bounds() -> tuple[tuple[float, float, float, float], ...]:
    """(s_lo, s_hi, ρ_s, ρ_d) for every box of k ∈ (1, K_BIG] of :func:`_outer_cover`: the range of
    the exact s on the box and the relative errors of the computed s and d (the prefix of
    :func:`outer_prefix`, k → S, d, s)."""
    prog = Program(("k",), tuple(outer_prefix()[:4]), ("s", "d", "S"))
    out = []
    for lo, hi in _outer_cover():
        b = analyse(prog, {"k": Interval.of(lo, hi)})
        out.append((b["s"].value.lo, b["s"].value.hi, b["s"].rel, b["d"].rel, b["S"].rel if lo > 1.0 else 0.0))
    return tuple(out)


def _prefix_errors(lo: float, hi: float) -> tuple[float, float, float]:
    """(ρ_s, ρ_d, ρ_S): the largest over the boxes of k whose s meets [lo, hi] (ρ_S: the relative
    error of S, 0 at k = 1 where S = 0 exactly)."""
    rows = [r[2:] for r in _prefix_bounds() if r[1] >= lo and r[0] <= hi]
    return tuple(max(r[i] for r in rows) for i in range(3))


def _poly_program(name: str) -> Program:
    """s → z → w → P_q (the polynomial part of the outer piece), or its tail R = P − c0_hi for the
    moments (whose output adds c0_hi apart)."""
    return Program(("s",), tuple(outer_prefix()[4:] + outer_value(name)[:1]), (f"{'p' if name == 'force' else 'r'}{TAGS[name]}",))


def _compensated_output_bound(name: str, R: Interval, err_R: float, rho_S: float) -> float:
    """Relative bound of the moments' compensated output (:func:`compensated_outer`) on a box where
    the exact tail lies in R and the computed one within err_R of it, S within ρ_S relative.

    M_h = fl(c0·k) + (err + fl(R̂·k)): against P·k, err_R + u|R̂| + u|err/k + R̂| + u|M_h/k|, over P.
    M with d̂ = dh + dl (exact), rem* = c0/4 − q·d̂ (|rem*| ≤ 2u(c0/4)(1 + 3u)), A* = rem* + R/4 and
    B = fl(q·(4/c0)) = (1 + β)/d̂, |β| ≤ ρ_B ≤ 4u + 20u²: |M̂ − P/(4d̂)|·d̂ ≤
    u(P/4 + …) + u|Â|(1 + ρ_B) + |Â − A*|(1 + ρ_B) + |A*|ρ_B, |Â − A*| ≤ 4u|rem*| + err_R/4 + u|Â|; then
    d̂ = d(1 + ε), |ε| ≤ ρ_S/3 (0.25|Ŝ − S| ≤ ρ_S·d/3).
    """
    c0 = coefficients(name)[0]
    P = Interval.of(c0) + R
    pmin, pmax = P.mig(), add_up(P.mag(), err_R)
    rmag = add_up(R.mag(), err_R)
    if name == "moment_about_ic":
        e = add_up(err_R, mul_up(U, rmag), mul_up(U, add_up(mul_up(U, c0), mul_up(rmag, 1 + U))),
                   mul_up(U, add_up(pmax, mul_up(2 * U, pmax))))
        return div_up(e, pmin)
    rem = mul_up(2 * U * (1 + 4 * U), 0.25 * c0)
    rho_b = add_up(4 * U, 20 * U * U)                  # (1 + u)³(1 − u)/(1 − 2u) − 1 ≤ 4u + 20u²
    a_star = add_up(rem, 0.25 * rmag)
    da = add_up(mul_up(4 * U, rem), 0.25 * err_R, mul_up(U, mul_up(a_star, 1 + 4 * U)))
    a_hat = add_up(a_star, da)
    e = add_up(mul_up(U, 0.25 * pmax * (1 + 4 * U)), mul_up(U * (1 + U), mul_up(a_hat, 1 + rho_b)),
               mul_up(da, 1 + rho_b), mul_up(a_star, rho_b))
    rel = div_up(e, down(0.25 * pmin * (1 - U)))
    eps = div_up(rho_S, 3.0)
    return add_up(rel, eps, mul_up(rel, eps))


def _output_program(name: str) -> Program:
    """(P_q, d, k) → the value."""
    return Program((f"p{TAGS[name]}", "d", "k"), tuple(outer_value(name)[1:]), (f"b{TAGS[name]}",))


T_BOXES = 512  # boxes of s = 1 − t ∈ [0, 1] for the polynomial part of the outer piece


@lru_cache(maxsize=None)
def evaluation_bound(name: str) -> dict:
    """The a-priori bounds of the float64 program of ``name`` against its exact-arithmetic twin, in
    ulps: {"inner": k ∈ [2^-1022, 1]; "outer": k ∈ (1, K_BIG]; "big": (K_BIG, DMAX] where the
    value is normal; "subnormal": the absolute bound where it may be subnormal, in units of
    2^-1074 (M for k ≳ 9e306)}.

    On (1, K_BIG] in two stages, so that no interval of k is wide where t is nearly constant: the
    prefix k → (s, d) gives relative bounds ρ_s, ρ_d over every box of k (:func:`_prefix_bounds`);
    the rest, s → z → P → value, is bounded on T_BOXES boxes of s = 1 − t ∈ [0, 1]: its rounding
    for the computed s as input, plus max|∂P/∂s|·ρ_s·s for the error of s
    (:func:`.rounding.slopes`), then the value with d carrying its error ρ_d.  Beyond K_BIG the
    program (s = 0 exactly) is bounded on every binade of k, and the deviation of s = 0,
    d = 3k/4 from s(k) ≤ 2⁻⁶⁴, d(k) (relative 2⁻⁶⁵) is added: max|P'|·2⁻⁶⁴/min|P| + 2⁻⁶⁵.

    >>> {key: round(v, 2) for key, v in evaluation_bound("force").items()}
    {'inner': 4.54, 'outer': 1.54, 'big': 1.34, 'subnormal': 0.0}
    >>> round(evaluation_bound("moment")["subnormal"], 2)              # M < 2^-1022 for k > 9e306
    7.0
    """
    _, inner, _ = _inner_choice(name)
    poly, output = _poly_program(name), _output_program(name)
    p, out = f"p{TAGS[name]}", f"b{TAGS[name]}"
    rel = 0.0
    k_box = Interval(1.0, DMAX)
    for i in range(T_BOXES):
        lo, hi = i / T_BOXES, (i + 1) / T_BOXES
        rs, rd, rS = _prefix_errors(lo, hi)
        d_box = Bound(Interval(0.5, 2.0**33), mul_up(rd, 2.0**33), rd)
        s_box = Interval(down(lo * down(1 - rs)), up(hi * up(1 + rs)))     # the computed s lies in it
        b = analyse(poly, {"s": s_box})[poly.outputs[0]]
        _, slope = slopes(poly, {"s": s_box}, "s")[poly.outputs[0]]
        err = add_up(b.abs, mul_up(slope.mag(), mul_up(rs, hi)))
        if name != "force":
            rel = max(rel, _compensated_output_bound(name, b.value, err, rS))
            continue
        if b.value.mig() <= err:
            raise RoundingError(f"{name}: P may vanish for s in [{lo}, {hi}]")
        p_in = Bound(b.value, err, div_up(err, b.value.mig()))
        rel = max(rel, analyse(output, {p: p_in, "d": d_box, "k": k_box})[out].rel)
    big = specialize(outer_program((name,)), {"k": (math.nextafter(K_BIG, math.inf), math.inf)})
    rel_big, sub = _cover_bound(big, big.outputs[0], _big_cover())
    c = coefficients(name)
    cs = exact_coeffs(c)
    pmin = abs(cs[0]) - sum(abs(x) / 2**j for j, x in enumerate(cs) if j)
    dev = float(_derivative_bound(c) * Fraction(1, 2**64) / pmin + Fraction(1, 2**65)) * (1 + 2.0**-50)
    return {"inner": inner, "outer": ulps(rel), "big": ulps(add_up(rel_big, dev)), "subnormal": sub}


@lru_cache(maxsize=None)
def _compensated_cover() -> tuple[tuple[float, float], ...]:
    """Boxes of k covering [2^-1022, 1], fine where v = k² or 1 − k² moves (k ≥ 2^-20), cut at 1/2."""
    pts = floats_between(2.0**-1022, 2.0**-20, 60) + floats_between(2.0**-20, 0.5, 400)[1:] + floats_between(0.5, 1.0, 256)[1:]
    return tuple(zip(pts[:-1], pts[1:]))


def compensated_bound(name: str) -> float:
    """A-priori bound in ulps of the compensated inner piece (:func:`_compensated`), k ∈ [2^-1022, 1];
    inf where the form has no compensated variant (the force: k·E(v)).

    The head is exact: ah + al = K_1,hi·vh and s + e = K_0,hi + ah (Fast2Sum).  So the computed
    value differs from V = K_0 + K_1 v + K_2 v² (v = vh + vl exactly, |vl| ≤ 2u·max(1, v)) by the
    rounding of ``lo`` against its exact-arithmetic value (bounded by :mod:`.rounding` over the box,
    with al ∈ ±u|K_1,hi vh| and vl as exact inputs), u|e + lo| and u|value| (the last two
    additions), the Taylor rest |K_2| vl², and the splits |K_i − K_i,hi − K_i,lo| ≤ 2⁻¹⁰⁰|K_i|
    (i = 0, 1); over min|V| on the box.  K_2's own rounding is the piece's model error
    (:func:`_inner_choice`).

    >>> round(compensated_bound("moment"), 2), round(compensated_bound("moment_about_ic"), 2), compensated_bound("force")
    (2.88, 1.34, inf)
    """
    if not stable_forms.has_compensated_form(name):
        return math.inf
    form = stable_forms.inner_form(name)
    K0h, K0l, K1h, K1l, K2 = inner_constants(name)
    tag = TAGS[name]
    # the kernel's own statement for lo, its inputs vh, vl and al taken as exact floats of the box
    vh, vl = {"k2": (f"{tag}_ph", f"{tag}_pl"), "w_in": (f"{tag}_wh", f"{tag}_wl")}[form.var]
    lo_name = f"{tag}_lo"
    lo_prog = Program((vh, vl, f"{tag}_al"), ((lo_name, dict(_compensated(form, tag))[lo_name]),), (lo_name,))
    vfun = {"k2": lambda x: x * x, "w_in": lambda x: (1 - x) * (1 + x)}[form.var]
    split_rest = mul_up(2.0**-100, add_up(abs(K0h), abs(K1h)))
    worst = 0.0
    for lo, hi in _compensated_cover():
        vs = sorted(float(vfun(Fraction(x))) for x in (lo, hi))
        vlm = mul_up(2 * U, max(1.0, vs[1]))             # |vl| = |v − vh|
        vbox = Interval(max(0.0, down(down(vs[0]) - vlm)), up(up(vs[1]) + vlm))
        alm = mul_up(U, mul_up(abs(K1h), vbox.mag()))
        b = analyse(lo_prog, {vh: vbox, vl: Interval(-vlm, vlm), f"{tag}_al": Interval(-alm, alm)})[lo_name]
        V = Interval.of(K0h) + Interval.of(K1h) * vbox + Interval.of(K2) * (vbox * vbox)
        vmin = down(V.mig() - up(abs(K0l) + mul_up(abs(K1l), vbox.mag())))   # |V| with the low parts
        if vmin <= 0:
            raise RoundingError(f"{name}: the value may vanish for k in [{lo}, {hi}]")
        e_mag = mul_up(U, add_up(abs(K0h), mul_up(abs(K1h), vbox.mag())))
        lo_mag = add_up(b.value.mag(), b.abs)
        err = add_up(b.abs, mul_up(U, add_up(e_mag, lo_mag)), mul_up(U, add_up(V.mag(), e_mag, lo_mag, b.abs)),
                     mul_up(abs(K2), mul_up(vlm, vlm)), split_rest)
        worst = max(worst, div_up(err, vmin))
    return ulps(worst)


# ================================================================ measured accuracy ==============

def sample_points(n: int = 1500) -> list[float]:
    """Machine-independent sample points of every piece: n log-uniform k in [2^-60, 2^60] (exact
    arithmetic, rounded once), k = 1 ± j ulp, k = 1 ± 2^-j, K_BIG and its neighbours, 2^j up to
    2^1023, the largest float, 0 and inf.

    >>> pts = sample_points()
    >>> len(pts), pts[:2], pts[-2:]
    (1676, [0.0, 5e-324], [1.7976931348623157e+308, inf])
    >>> all(x in pts for x in (math.nextafter(1.0, 0.0), 1.0, math.nextafter(1.0, 2.0), K_BIG))
    True
    """
    with mpmath.workdps(30):
        lo, hi = mpmath.log(2) * -60, mpmath.log(2) * 60
        ks = [float(mpmath.exp(lo + (hi - lo) * (i + mpmath.mpf(1) / 3) / n)) for i in range(n)]
    ks += [1.0 + j * 2.0**-52 for j in range(1, 9)] + [1.0 - j * 2.0**-53 for j in range(1, 9)]
    ks += [1.0 + 2.0**-j for j in range(1, 53)] + [1.0 - 2.0**-j for j in range(1, 54)]
    ks += [math.nextafter(K_BIG, 0), K_BIG, math.nextafter(K_BIG, math.inf)]
    ks += [2.0**j for j in range(-1074, 1024, 37)] + [DMAX, 0.0, 1.0, math.inf]
    return sorted(set(ks))


def _reference(name: str, k: float) -> mpmath.mpf:
    if k == math.inf:
        return {"force": mpmath.mpf(1), "moment": mpmath.mpf(0), "moment_about_ic": mpmath.inf}[name]
    return law_value(name, k, 40)


def ulp_error(v: float, ref: mpmath.mpf) -> float:
    """|v − ref| in ulps of ref rounded to float (at 40 digits); where ref is inf or 0, 0 if v is
    ref, else inf.

    The float 0.1 is 1/10 + 1/(5·2^55) and its ulp 2^-56: 2/5 of an ulp off (correctly rounded):

    >>> ulp_error(math.nextafter(1.0, 2.0), mpmath.mpf(1))
    1.0
    >>> with mpmath.workdps(40):
    ...     round(ulp_error(0.1, mpmath.mpf(1) / 10), 12)
    0.4
    >>> ulp_error(math.inf, mpmath.inf), ulp_error(1e300, mpmath.inf)
    (0.0, inf)
    """
    if mpmath.isinf(ref):
        return 0.0 if v == math.inf else math.inf
    rf = float(ref)
    if rf == 0:
        return 0.0 if v == 0 else math.inf
    with mpmath.workdps(40):
        return float(abs(mpmath.mpf(v) - ref) / math.ulp(rf))


def twin_module(text: str) -> types.ModuleType:
    """The generated text as a module of ``contensou_sym.numeric`` (its NumPy twins are called,
    nothing is compiled).

    The committed kernels' twins: F(0) = 0, F(∞) = 1, M(∞) = 0 and M(0) = 3π/16 rounded once,
    and within an ulp of the exact F at k = 1/2, 1, 2:

    >>> import numpy as np
    >>> mod = twin_module(NUMERIC_PATH.read_text(encoding="utf-8"))
    >>> ks = [0.0, 0.5, 1.0, 2.0, math.inf]
    >>> F, M = (x.tolist() for x in mod.friction_array(np.array(ks)))
    >>> F[0], F[-1], M[-1]
    (0.0, 1.0, 0.0)
    >>> with mpmath.workdps(30):
    ...     M[0] == float(3 * mpmath.pi / 16)
    True
    >>> max(ulp_error(v, law_value("force", kk, 40)) for kk, v in zip(ks[1:4], F[1:4])) < 1
    True
    """
    mod = types.ModuleType("contensou_sym.numeric._friction_generated_build")
    mod.__package__ = "contensou_sym.numeric"
    exec(compile(text, "<friction kernels>", "exec"), mod.__dict__)  # noqa: S102 - our own generated text
    return mod


def measured(body_text: str) -> dict:
    """{name: (piece → (peak ulp, rms ulp, points))} of the NumPy twins in ``body_text`` on
    :func:`sample_points` against the closed forms at 40 digits.

    The committed kernels (a second): every peak within the piece's budget, model error plus
    a-priori bound:

    >>> meas = measured(NUMERIC_PATH.read_text(encoding="utf-8"))
    >>> peak, rms, n = meas["force"]["outer"]
    >>> f"{peak:.2f} {rms:.2f}", n
    ('0.65 0.21', 838)
    >>> all(peak <= p.model + p.bound for name in QUANTITIES
    ...     for p, (peak, _, _) in zip(pieces(name), (meas[name]["inner"], meas[name]["outer"])))
    True
    """
    import numpy as np

    mod = twin_module(body_text)
    ks = np.array(sample_points())
    out = {}
    for name in QUANTITIES:
        with np.errstate(all="ignore"):
            vals = getattr(mod, f"{name}_array")(ks)[0]
        errs = {"inner": [], "outer": []}
        for kk, v in zip(ks.tolist(), vals.tolist()):
            errs["inner" if kk <= 1 else "outer"].append(ulp_error(v, _reference(name, kk)))
        out[name] = {p: (max(e), math.sqrt(sum(x * x for x in e) / len(e)), len(e)) for p, e in errs.items()}
    return out


# ================================================================ the text ======================

@dataclass(frozen=True)
class Piece:
    """One piece of a quantity's kernel: its domain, how it is evaluated, its budget in ulps
    (model error, a-priori evaluation bound; ``subnormal``: the absolute bound, in units of
    2^-1074, where the value may be subnormal).

    >>> piece = pieces("moment")[1]
    >>> piece.domain, piece.form
    ('(1, inf]', 'P/(2k + S), P of degree 16 in t - 1/2')
    >>> print(f"{piece.model:.2f} {piece.bound:.2f} {piece.subnormal:.2f}")   # ulps; units of 2^-1074
    0.13 4.80 7.00
    """

    domain: str
    form: str
    model: float
    bound: float
    subnormal: float = 0.0


def pieces(name: str) -> tuple[Piece, Piece]:
    """The two pieces of ``name`` with their budgets (ulps of the exact value): the model error (on
    k ≤ 1 the rounding of the constant c, 2⁻¹⁰⁰ if compensated; on k > 1 the located fit error)
    and the a-priori evaluation bound (:func:`evaluation_bound`).

    >>> for name in QUANTITIES:
    ...     for p in pieces(name):
    ...         print(f"{name:16s} {p.domain:9s} {p.form:38s} {p.model:5.2f} {p.bound:5.2f}")
    force            [0, 1]    exact, Horner in 1 - k^2               0.35  4.54
    force            (1, inf]  min(P, 1), P of degree 17 in t - 1/2   0.08  1.54
    moment           [0, 1]    exact, Horner in 1 - k^2, compensated  0.13  2.88
    moment           (1, inf]  P/(2k + S), P of degree 16 in t - 1/2  0.13  4.80
    moment_about_ic  [0, 1]    exact, Horner in k^2, compensated      0.02  1.34
    moment_about_ic  (1, inf]  P k, P of degree 17 in t - 1/2         0.10  2.32
    """
    form = stable_forms.inner_form(name)
    kind, _, model_in = _inner_choice(name)
    b = evaluation_bound(name)
    d, _, (val, _) = _friction_kernel_data.FITS[name]
    value = {"force": "min(P, 1)", "moment": "P/(2k + S)", "moment_about_ic": "P k"}[name]
    var = {"k2": "k^2", "w_in": "1 - k^2"}[form.var]
    return (Piece("[0, 1]", f"exact, Horner in {var}" + (", compensated" if kind == "compensated" else ""),
                  model_in, b["inner"]),
            Piece("(1, inf]", f"{value}, P of degree {d} in t - 1/2", abs(float(val)) * 2**53,
                  max(b["outer"], b["big"]), b["subnormal"]))


def accuracy_table(meas: dict) -> list[str]:
    """The header table: per quantity and piece, the domain, the form, the model error and the
    a-priori evaluation bound (ulps), and the measured peak and rms ulp error.

    The table of the committed kernels, as their file's header states it:

    >>> rows = accuracy_table(measured(NUMERIC_PATH.read_text(encoding="utf-8")))
    >>> for row in rows:
    ...     print(row)
    quantity         piece     form                                   model  bound  peak  rms
    ---------------  --------  -------------------------------------  -----  -----  ----  ----
    force            [0, 1]    exact, Horner in 1 - k^2                0.35   4.54  1.96  0.47
    force            (1, inf]  min(P, 1), P of degree 17 in t - 1/2    0.08   1.54  0.65  0.21
    moment           [0, 1]    exact, Horner in 1 - k^2, compensated   0.13   2.88  0.78  0.26
    moment           (1, inf]  P/(2k + S), P of degree 16 in t - 1/2   0.13   4.80  1.11  0.49
    moment_about_ic  [0, 1]    exact, Horner in k^2, compensated       0.02   1.34  0.50  0.25
    moment_about_ic  (1, inf]  P k, P of degree 17 in t - 1/2          0.10   2.32  0.70  0.20
    <BLANKLINE>
    moment on (1, inf] where the value is subnormal: within the bound plus 7.00 x 2^-1074
    >>> all("    " + row in NUMERIC_PATH.read_text(encoding="utf-8") for row in rows if row)
    True
    """
    rows = ["quantity         piece     form                                   model  bound  peak  rms",
            "---------------  --------  -------------------------------------  -----  -----  ----  ----"]
    notes = []
    for name in QUANTITIES:
        for piece, key in zip(pieces(name), ("inner", "outer")):
            peak, rms, _ = meas[name][key]
            rows.append(f"{name:16s} {piece.domain:9s} {piece.form:38s} {piece.model:5.2f}  {piece.bound:5.2f}  "
                        f"{peak:4.2f}  {rms:4.2f}")
            if piece.subnormal:
                notes.append(f"{name} on {piece.domain} where the value is subnormal: within the bound plus "
                             f"{piece.subnormal:.2f} x 2^-1074")
    return rows + [""] + notes if notes else rows


def loop_lines(fname: str, n_outputs: int, doc: str, body: list[str], values: Sequence[str]) -> list[str]:
    """The numba loop ``{fname}_loop(karr, out0, …)``: for each k the printed statements ``body``
    (indented for the loop), then ``out_j[i] = values[j]``; returns the number of k that are not ≥ 0
    (the wrapper raises then)."""
    outs = ", ".join(f"out{j}" for j in range(n_outputs))
    lines = ["@jit", f"def {fname}_loop(karr, {outs}):",
             f'    """{doc}: fill {outs} from karr; return the number of karr[i] that are not >= 0."""',
             "    bad = 0", "    for i in range(karr.shape[0]):", "        k = karr[i]", "        bad += not k >= 0.0"]
    lines += body
    lines += [f"        out{j}[i] = {v}" for j, v in enumerate(values)]
    return lines + ["    return bad"]


def _loop_function(fname: str, names: tuple[str, ...], doc: str) -> list[str]:
    """The numba loop: both pieces for every k and a select (no branch, so it vectorises)."""
    inner, outer = inner_program(names), outer_program(names)
    body = scalar_lines(inner.body, "        ") + scalar_lines(outer.body, "        ")
    return loop_lines(fname, len(names), doc, body,
                      [f"{a} if k <= 1.0 else {b}" for a, b in zip(inner.outputs, outer.outputs)])


def _scalar_function(fname: str, names: tuple[str, ...], doc: str) -> list[str]:
    """One float k ≥ 0 (for compiled callers, e.g. the engines' implicit step): the loop's own
    arithmetic, so the same numbers bit for bit; returns one value, or a tuple for several."""
    inner, outer = inner_program(names), outer_program(names)
    lines = ["@jit", f"def {fname}_scalar(k):", f'    """{doc} at one float k >= 0 (the arithmetic of {fname}_loop)."""']
    lines += scalar_lines(inner.body, "    ") + scalar_lines(outer.body, "    ")
    values = [f"({a} if k <= 1.0 else {b})" for a, b in zip(inner.outputs, outer.outputs)]
    lines.append(f"    return {', '.join(values)}")
    return lines


NP_BLOCK = 8192  # inputs per block of the NumPy twins (the temporaries stay in cache)


def _twin_pieces(names: tuple[str, ...]) -> list[tuple[str, Program]]:
    """(NumPy mask, program) of each piece of the NumPy twin: k ≤ 1; 1 < k ≤ K_BIG and k > K_BIG
    (with inf and NaN), the outer program specialised to each range (:func:`.straight_line.
    specialize`: the selections decided there replaced by what they select, the same numbers)."""
    outer = outer_program(names)
    return [("k <= 1.0", inner_program(names)),
            (f"(k > 1.0) & (k <= {K_BIG!r})", specialize(outer, {"k": (math.nextafter(1.0, 2.0), K_BIG)})),
            (f"~(k <= {K_BIG!r})", specialize(outer, {"k": (math.nextafter(K_BIG, math.inf), math.inf)}))]


def twin_lines(fname: str, pieces: Sequence[tuple[str, Program]], n_outputs: int, doc: str) -> list[str]:
    """The NumPy twin ``{fname}_array(k)``: each piece (mask, program) on the indices of its own k, in
    blocks of NP_BLOCK, scattered back (a NaN goes to the last piece and comes out NaN)."""
    fns = ", ".join(f"(numpy.flatnonzero({mask}), _piece_{fname}_array_{i})" for i, (mask, _) in enumerate(pieces))
    lines = [f"def {fname}_array(k):", f'    """{doc} (NumPy)."""',
             f"    outs = tuple(numpy.empty_like(k) for _ in range({n_outputs}))",
             f"    for idx, fn in ({fns}):",
             f"        for lo in range(0, idx.size, {NP_BLOCK}):",
             f"            j = idx[lo:lo + {NP_BLOCK}]",
             "            vals = fn(k[j])"]
    lines += [f"            outs[{j}][j] = vals[{j}]" for j in range(n_outputs)]
    lines.append("    return outs")
    for i, (_, prog) in enumerate(pieces):
        lines += ["", "", f"def _piece_{fname}_array_{i}(k):"]
        lines += array_lines(prog.body, "    ")
        lines.append(f"    return ({', '.join(prog.outputs)},)")
    return lines


def _pade_lines() -> list[str]:
    """The fits (1.4), (1.6) in their printed form, one division, for k ≤ PADE_BIG; beyond it the
    leading term at infinity: the limit L when deg p = deg q, L1/k when deg q = deg p + 1
    (:func:`.stable_forms.pade_far_bound`: |fit − far form| ≤ 2⁻⁶⁰ |far form| there)."""
    big = stable_forms.PADE_BIG
    lines = []
    for fname, expr, eq in (("force_pade", pade.force_pade(), "(1.4)"), ("moment_pade", pade.moment_pade(), "(1.6)")):
        num, den = sp.fraction(sp.cancel(expr))
        drop = sp.degree(den, K) - sp.degree(num, K)
        if drop not in (0, 1):
            raise stable_forms.RewriteError(f"no far form for a fit with deg q - deg p = {drop}: {expr}")
        L, C = stable_forms.pade_far_bound(sp.cancel(expr * K**drop))
        if L == 0 or not C / big < sp.Rational(1, 2**60) * abs(L):
            raise stable_forms.RewriteError("PADE_BIG too small")
        k = Var("k")
        kc = minimum(k, float(big))
        pn = sp.Poly(num, K).all_coeffs()[::-1]
        pd = sp.Poly(den, K).all_coeffs()[::-1]
        fl = lambda c: float(sp.N(c, 40))  # noqa: E731
        near = horner([fl(c) for c in pn], Var("kc")) / horner([fl(c) for c in pd], Var("kc"))
        far: Node = Const(fl(L)) / k if drop else Const(fl(L))
        note = f"for k > 2**1000 ({L})/k" if drop else f"for k > 2**1000 the limit {L}"
        prog = Program(("k",), (("kc", kc), ("v", where(k <= float(big), near, far))), ("v",))
        lines += ["", "", "@jit", f"def {fname}_loop(karr, out0):",
                  f'    """Eq. {eq}: {expr}; {note} (|fit - far form| <= {C}/k)."""',
                  "    bad = 0", "    for i in range(karr.shape[0]):", "        k = karr[i]",
                  "        bad += not k >= 0.0", *scalar_lines(prog.body, "        "), "        out0[i] = v",
                  "    return bad", "", "", "@jit", f"def {fname}_scalar(k):",
                  f'    """Eq. {eq} at one float k >= 0 (the arithmetic of {fname}_loop)."""',
                  *scalar_lines(prog.body, "    "), "    return v", "", "",
                  f"def {fname}_array(k):", f'    """Eq. {eq}: {expr} (NumPy)."""',
                  "    with numpy.errstate(over='ignore', invalid='ignore', divide='ignore'):",
                  *array_lines(prog.body, "        "), "    return (v,)"]
    return lines


HEADER = '''"""Generated by ``contensou-sym regenerate`` from contensou_sym.generate.friction_kernels; DO NOT EDIT.

The exact Hertz law (1.3), (1.5), M_h in float64.  k <= 1: the exact polynomial.  k > 1: with
S = sqrt((k - 1)(k + 1)), t = 3S/(2k + S) in (0, 1], z = t - 1/2 = 1/2 - 2/((k + S)(2k + S)),
F = min(P_F, 1), M = P_M/(2k + S), M_h = P_G k, each P a minimax polynomial in z, the moments'
leading term c0 (of P = c0 + R) exact by error-free transformations, as on k <= 1 their head
(friction_kernels.py: fits, error budget).  ``*_loop`` fill output arrays from a 1-D input and
``*_scalar`` take one float (compiled by numba when available), ``*_array`` are the pure-NumPy
twins: the same operations, the same numbers bit for bit.

Accuracy, in ulps of the exact value (relative bound x 2^53): model error (located maximum of
|P/H - 1| with the float64 coefficients, 50 digits), a-priori evaluation bound of the float64
program over every float of the piece, and the error measured against the closed forms at 40
digits on %(npoints)d machine-independent points (peak, rms):

%(table)s
"""
# fmt: off
# ruff: noqa
import math

import numpy

from ._kernels import dekker_product_error, jit, product_error
'''


def _body() -> list[str]:
    edges = (1.0, K_BIG, float(stable_forms.PADE_BIG))
    lines: list[str] = ["", "", f"EDGES = {edges!r}  # where a piece ends or a clip starts (k = 1, K_BIG, the fits' far form)"]
    used = tables(p.body for _, names, _ in FUNCTIONS for p in (inner_program(names), outer_program(names)))
    lines += [""] + table_lines(used, table_notes())
    for fname, names, doc in FUNCTIONS:
        lines += ["", ""] + _loop_function(fname, names, doc)
        lines += ["", ""] + _scalar_function(fname, names, doc)
        lines += ["", ""] + twin_lines(fname, _twin_pieces(names), len(names), doc)
    lines += _pade_lines()
    return lines


def numeric_source() -> str:
    """Text of ``numeric/_friction_generated.py``.

    Five seconds (it locates the fits' maxima again and measures): shown, not run.

    >>> numeric_source() == NUMERIC_PATH.read_text(encoding="utf-8")          # doctest: +SKIP
    True
    """
    if not hertz_fits.moebius_holds():
        raise DerivationError("t = 3S/(2k + S) is not the Moebius image of y = S/k")
    for name in QUANTITIES:
        if stable_forms.has_compensated_form(name) and not stable_forms.compensated_rewrite_holds(name):
            raise DerivationError(f"{name}: the compensated inner form is not the branch")
    problems = data_problems()
    if problems:
        raise DerivationError("; ".join(problems))
    body = _body()
    imports = HEADER.split('"""\n# fmt: off\n', 1)[1]
    meas = measured("# fmt: off\n" + imports + "\n".join(body) + "\n")
    table = "\n".join("    " + row for row in accuracy_table(meas))
    head = HEADER % {"table": table, "npoints": len(sample_points())}
    return head + "\n".join(body) + "\n"


def main(argv: list[str] | None = None) -> int:
    """``python -m contensou_sym.generate.friction_kernels [--numeric-only]``: refit, write both files."""
    import argparse
    import importlib

    ap = argparse.ArgumentParser(description=main.__doc__)
    ap.add_argument("--numeric-only", action="store_true", help="only rewrite the kernels")
    args = ap.parse_args(argv)
    if not args.numeric_only:
        DATA_PATH.write_text(data_source(fit_data()), encoding="utf-8")
        importlib.reload(_friction_kernel_data)
        evaluation_bound.cache_clear()
    NUMERIC_PATH.write_text(numeric_source(), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
