"""The uniform-pressure law in float64, built like the Hertz kernels: one log form per branch.

For each quantity (:mod:`contensou_sym.derive.uniform_fits`), with m₁ = 1 − m (m = k² on k ≤ 1,
1/k² on k > 1) computed without cancellation, m₁ = (1 − k)(1 + k) or (k − 1)(k + 1)/k²
(compensated, one division),

    q = w(k)·G(m₁),   G = R(z) − ln(m₁)·m₁·T₁(z),   z = m₁ − 1/2,

with w = k, 1, 1 on k ≤ 1 for F, M, M_h and 1, 1/k, k on k > 1, R and T₁ polynomials fitted on all
of m₁ ∈ [0, 1] (the constant of R as two floats), ln by the straight-line program of
:mod:`.logarithm` (no libm: the same bits in numba, NumPy and C).  M on k > 1 is the exception
(its G has parts of order 1/m², :data:`.uniform_fits.SPECS`): M = k·H(m₁) with H = G·m in the
same form on 1 < k ≤ 2, and M = P(1/8 − 1/k²)/k, a polynomial, on k > 2.  k = 1 gives m₁ = 0 and
G = R(−1/2) (ln is taken of 1 there: T vanishes); beyond K_BIG = 2^32, k is clipped and m₁ = 1.  One branch-free
program for every k ≥ 0, selections between the sides' coefficients: no series pieces, no
double-double, no AGM.

The budget in the generated file's header, as for the Hertz law (:mod:`.friction_kernels`):
the model error of the rounded coefficients located at 60 digits (≤ 2⁻⁵⁵, committed in
``_uniform_kernel_data.py``, located again by :func:`data_problems`), the a-priori evaluation
bound (:mod:`.rounding`: k → m₁, 1/k, 1/k² on boxes of k; m₁ → G on boxes of m₁ with the
logarithm's rule and the derivative for the error of m₁; then the weight), and the errors
measured against the closed forms.  ``python -m contensou_sym.generate.uniform_kernels [--only
KEY …]`` refits (a minute per fit).

The text also keeps the series in k² and 1/k² and the thresholds that the disk
(:mod:`contensou_sym.numeric.disk`) reads.
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import lru_cache
from pathlib import Path

import mpmath
import sympy as sp

from ..derive import contact, uniform_fits
from ..derive.calculus import DerivationError
from ..derive.minimax import located_maximum_of
from ..derive.symbols import k
from ..derive.uniform import branches, disk_thresholds, limits, mpmath_law, parameter_series
from . import _uniform_kernel_data, logarithm
from .friction_kernels import (DMAX, MODEL_TOL, TAGS, exact_coeffs, floats_between, loop_lines, poly_nodes,
                               twin_lines, twin_module, ulp_error, ulps)
from .rounding import Interval, add_up, analyse, div_up, down, mul_up, slopes, up
from .straight_line import (Const, Node, Program, Var, coefficient_table, expand, horner2, log, maximum, minimum,
                            product_error, scalar_lines, specialize, table_lines, tables, where)

__all__ = ["QUANTITIES", "DEGREES", "K_BIG", "FUNCTIONS", "fit_data", "data_source", "committed_data_source",
           "data_problems", "coefficients", "program", "twin_pieces", "evaluation_bound", "reference", "measured",
           "accuracy_table", "numeric_source", "main"]

QUANTITIES = contact.QUANTITIES
#: degree n of R and n − 1 of T₁ (no T₁: the far piece) per fit: the least with model error ≤ 2⁻⁵⁵
DEGREES = {"force:inner": 11, "moment:inner": 10, "moment:outer": 10, "moment:outer:far": 11,
           "moment_about_ic:inner": 10, "moment_about_ic:outer": 10}
K_BIG = 2.0**32
FUNCTIONS = (
    ("force", ("force",), "F/(Nf) under uniform pressure"),
    ("moment", ("moment",), "M/(Nf eps) under uniform pressure"),
    ("moment_about_ic", ("moment_about_ic",), "M_h/(Nf eps) under uniform pressure"),
    ("friction", ("force", "moment"), "(F, M) under uniform pressure, sharing ln m1"),
)
DATA_PATH = Path(__file__).with_name("_uniform_kernel_data.py")
NUMERIC_PATH = Path(__file__).resolve().parents[1] / "numeric" / "_uniform_generated.py"


# ================================================================ the committed fits ============

def _side(name: str, side: str) -> str:
    """The fitted function of a branch (the force's outer branch is the inner Φ)."""
    return "inner" if name == "force" else side


def _key(name: str, side: str) -> str:
    """The key of the fit of a branch near k = 1 (:data:`.uniform_fits.SPECS`)."""
    return f"{name}:{_side(name, side)}"


def _approx(spec, r: list[Fraction], t: list[Fraction]):
    rm = [mpmath.mpf(x.numerator) / x.denominator for x in r]
    tm = [mpmath.mpf(x.numerator) / x.denominator for x in t]
    return lambda m1: uniform_fits.log_form(rm, tm, m1, spec.centre)


def _grid(spec) -> tuple[list, list]:
    """(points for locating the extrema, points to check) of m₁ ∈ (lo, hi]: Chebyshev, and
    log-spaced where lo = 0."""
    with mpmath.workdps(30):
        lo = mpmath.mpf(int(spec.lo.p)) / int(spec.lo.q)
        hi = mpmath.mpf(int(spec.hi.p)) / int(spec.hi.q)
        n = 1500
        pts = [lo + (hi - lo) * (1 - mpmath.cospi(mpmath.mpf(i) / n)) / 2 for i in range(1 if spec.lo == 0 else 0, n + 1)]
        if spec.lo == 0:
            pts += [mpmath.mpf(10) ** (-mpmath.mpf(j) / 8) for j in range(24, 320)]
        check = [lo + (hi - lo) * (1 - mpmath.cospi((mpmath.mpf(i) + mpmath.mpf(1) / 3) / 500)) / 2 for i in range(500)]
    return pts, check


@lru_cache(maxsize=None)
def _certificate(key: str, r: tuple, t: tuple) -> tuple[str, str]:
    """(located maximum of the rounded log form's relative error, m₁ there), at 60 digits; kept per
    coefficient set, so that a check of changed data re-locates only what changed."""
    spec = uniform_fits.SPECS[key]
    with mpmath.workdps(60):
        pts, check = _grid(spec)
        return located_maximum_of(lambda x, d: uniform_fits.target_value(spec, x, d),
                                  _approx(spec, exact_coeffs(r), [Fraction(x) for x in t]), pts, check)


def fit_data(keys=None) -> dict:
    """{key: (n, (r0_hi, r0_lo, r_1 … r_n), (t_0 … t_{n−1}) or (), (located max, m₁ there))} of
    :data:`.uniform_fits.SPECS`; ``keys``: refit only these, keep the committed others.

    Remez at 60 digits, a minute and a half for one key here: shown, not run.  The refit gives the
    committed data digit for digit:

    >>> fit_data(["force:inner"]) == _uniform_kernel_data.FITS                  # doctest: +SKIP
    True
    """
    out = {}
    for key, n in DEGREES.items():
        if keys is not None and key not in keys:
            out[key] = _uniform_kernel_data.FITS[key]
            continue
        spec = uniform_fits.SPECS[key]
        r, t, _ = uniform_fits.fit(spec, n, n if spec.log else 0)
        with mpmath.workdps(60):
            hi = float(r[0])
            lo = float(r[0] - mpmath.mpf(hi))
        rr = (hi, lo, *(float(x) for x in r[1:]))
        tt = tuple(float(x) for x in t)
        out[key] = (n, rr, tt, _certificate(key, rr, tt))
    return out


def data_source(data: dict) -> str:
    """Text of :mod:`._uniform_kernel_data`.

    The force's fit: R of degree 11 (its constant as a pair), T₁ of degree 10, and the located
    maximum of H~/H − 1, −8.35e-18 (0.08 ulp), at m₁ = 0.0072:

    >>> text = data_source({"force:inner": _uniform_kernel_data.FITS["force:inner"]})
    >>> print(text[text.index("FITS = {"):].strip())
    FITS = {
        'force:inner': (11, (0.9644049713694541, -4.1435914228983656e-17, ...),
            (-0.09119420731638585, ...),
            ('-8.3478547721264277766e-18', '0.0072431819370710659174')),
    }
    """
    lines = ['"""The committed fits of the uniform-pressure kernels (generated: '
             '``python -m contensou_sym.generate.uniform_kernels``; do not edit).',
             "",
             "FITS  {key of uniform_fits.SPECS: (n, (r0_hi, r0_lo, r_1 … r_n), (t_0 … t_{n-1}) or (), (signed",
             "      located max of H~/H - 1 over the spec's m1 range, m1 where it occurs) (20 digits))}:",
             "      H~ = R(z) - ln(m1) m1 T1(z) (or R(z)), z = m1 - centre, R = sum r_i z^i, T1 = sum t_j z^j",
             '"""', "", "FITS = {"]
    for key, (n, r, t, cert) in data.items():
        lines += [f"    {key!r}: ({n}, {tuple(r)!r},", f"        {tuple(t)!r},", f"        {tuple(cert)!r}),"]
    lines += ["}", ""]
    return "\n".join(lines)


def committed_data_source() -> str:
    """Text of :mod:`._uniform_kernel_data` for the data it holds (its canonical form).

    >>> committed_data_source() == DATA_PATH.read_text(encoding="utf-8")
    True
    """
    return data_source(_uniform_kernel_data.FITS)


def coefficients(key: str) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """(R's coefficients (r0_hi, r0_lo, r_1, …), T₁'s) of a committed fit.

    At m₁ = 1 (k = 0) the log term vanishes and G = R(1/2): F/k → F'(0) = 1 and M(0) = 2/3,
    each correctly rounded; at m₁ = 0 (k = 1) G = R(−1/2) = F(1) = 8/(3π):

    >>> r, t = coefficients("force:inner")
    >>> len(r), len(t)                             # n = 11: r0_hi, r0_lo, r_1 … r_11; t_0 … t_10
    (13, 11)
    >>> from contensou_sym.generate.friction_kernels import poly_value_float
    >>> poly_value_float(r, 1.0), poly_value_float(coefficients("moment:inner")[0], 1.0)
    (1.0, 0.6666666666666666)
    >>> with mpmath.workdps(30):
    ...     poly_value_float(r, 0.0) == float(8 / (3 * mpmath.pi))
    True
    """
    _, r, t, _ = _uniform_kernel_data.FITS[key]
    return tuple(r), tuple(t)


def _g_value_float(r: tuple, t: tuple, m1: float) -> float:
    """G at m₁ = 1 (ln 1 = 0) or 0 (T vanishes) in Python floats, as the kernel computes it."""
    from .friction_kernels import poly_value_float

    return poly_value_float(r, m1)  # R at z = m1 − 1/2; the log term is an exact 0 at both ends


def data_problems() -> list[str]:
    """Re-check the committed fits: the located maximum of each rounded log form's error (50
    digits) must be the committed one (15 digits) and ≤ 2⁻⁵⁵; the kernel's G at m₁ = 1 (k → 0 and
    k → ∞) must be F'(0) = 1 and F(∞) = 1 for the force, and M_h/k → 1 (1.0 exactly: no overflow
    of M_h = G·k at the largest float).

    Fifty seconds of mpmath: shown, not run (``contensou-sym regenerate --check`` runs it).

    >>> data_problems()                                 # doctest: +SKIP
    []

    The committed maxima themselves are below the tolerance 2⁻⁵⁵:

    >>> all(abs(Fraction(val)) <= MODEL_TOL for *_, (val, _) in _uniform_kernel_data.FITS.values())
    True
    """
    problems = []
    if set(_uniform_kernel_data.FITS) != set(uniform_fits.SPECS):
        return [f"FITS: keys {sorted(_uniform_kernel_data.FITS)}, not those of SPECS"]
    for key, (n, r, t, (val_s, x_s)) in _uniform_kernel_data.FITS.items():
        if len(r) != n + 2 or len(t) != (n if uniform_fits.SPECS[key].log else 0):
            problems.append(f"FITS[{key!r}]: {len(r)}, {len(t)} coefficients for degree {n}")
            continue
        val, x_at = _certificate(key, tuple(r), tuple(t))
        if abs(mpmath.mpf(val) - mpmath.mpf(val_s)) > mpmath.mpf(10) ** -15 * abs(mpmath.mpf(val_s)):
            problems.append(f"FITS[{key!r}]: located max {val} at m1 = {x_at}, committed {val_s} at {x_s}")
        if abs(Fraction(val)) > MODEL_TOL:
            problems.append(f"FITS[{key!r}]: model error {val} > 2^-55")
        end = _g_value_float(tuple(r), tuple(t), 1.0)
        if key in ("force:inner", "moment_about_ic:outer") and end != 1.0:
            problems.append(f"FITS[{key!r}]: the kernel's G(m1 = 1) = {end!r}, not 1.0")
    return problems


# ================================================================ the programs ==================

def _m1_prefix() -> list[tuple[str, Node]]:
    """u = 1/max(k, 1), kc = k clipped to [1, K_BIG], q = kc², mq = 1/q; m₁ = (1 − k)(1 + k) on
    k ≤ 1 and, on k > 1, m₁ = (kc² − 1)/kc² compensated (:data:`COMPENSATED_M1`: within
    u(1 + 13u)·m₁ + 11u² of itself, so that M/k on 1 < k ≤ 2, which depends on m₁ like
    m = 1 − m₁, loses nothing there; at kc = K_BIG, q = 2⁶⁴ exactly, nh rounds to q and m₁ = 1,
    the value beyond): one division (mq) and products by mq.  At k = 1 (m₁ = 0) ln m₁ is the log program's
    finite value at 0 (:func:`.logarithm.log_statements`), multiplied by m₁ = 0: G = R(−1/2).
    L = ln m₁, z = m₁ − 1/2, w = z²."""
    kv = Var("k")
    kc, q, mq, m1 = Var("kc"), Var("q"), Var("mq"), Var("m1")
    nh, ql, t1, rq, c1 = (Var(n) for n in ("nh", "ql", "t1", "rq1", "c1"))
    return [("u", 1.0 / maximum(kv, 1.0)),
            ("kc", minimum(maximum(kv, 1.0), K_BIG)),
            ("q", kc * kc),
            ("mq", 1.0 / q),
            # kc² = q + ql (an error-free product), N = kc² − 1 = nh + ql with nh = q − 1 (exact
            # for q < 2⁵³), m₁ = N/kc²: t1 = fl(nh·mq), the exact remainder nh − t1·q (Sterbenz
            # and the product error), and the correction c1 = (N − t1·kc²)/kc² taken as a product by mq
            ("ql", product_error(kc, kc)), ("nh", q - 1.0),
            ("t1", nh * mq), ("rq1", (nh - t1 * q) - product_error(t1, q)), ("c1", ((rq + ql) - t1 * ql) * mq),
            ("m1", where(kv <= 1.0, (1.0 - kv) * (1.0 + kv), t1 + c1)),
            ("L", log(m1)),
            ("z", m1 - 0.5),
            ("w", Var("z") * Var("z"))]


#: (relative, absolute) error of the compensated m₁ on 1 < kc ≤ K_BIG, in units u = 2⁻⁵³ (the
#: rounding model of :mod:`.rounding`): |m̂₁ − m₁| ≤ rel·m₁ + abs.  nh = q − 1 is a multiple of
#: ulp(q) below q, exact for q < 2⁵³ (beyond, where kc² ≥ 2⁵², it is rounded: m₁ moves by at most
#: u(1 + 2u), which :func:`_prefix_errors` adds there); nh ≥ 2⁻⁵², |ql| ≤ u·q, t1 < 1.  mq = (1 + ε)/q,
#: t1 = nh·mq·(1 + ε'), |t1·q − nh| ≤ 2.01u·nh: fl(t1·q) is within a factor 2 of nh, nh − fl(t1·q)
#: is exact and rq1 is nh − t1·q rounded once (2.01u²·nh).  In X = (rq1 + ql) − t1·ql the three
#: further roundings are of terms at most 2.01u·nh + |ql|, 1.01|ql| and 2.02u·nh + 2.02|ql|:
#: |X − (N − t1·kc²)| ≤ 6.04u²·nh + 4.03u·|ql|.  X·mq for X/kc², kc² = q(1 + ql/q): the factors
#: are within 3.01u of 1, on |X| ≤ 2.03u·nh + 2.03|ql|: |c1 − c| ≤ 12.2u²·nh/q + 10.2u·|ql|/q ≤
#: 12.2u²·m₁ + 10.3u² (nh/q ≤ m₁ + 1.01u), c = m₁ − t1 the exact correction.  The last rounding
#: of t1 + c1 adds u·(m₁ + |c1 − c|).
COMPENSATED_M1 = (2.0**-53 + 13 * 2.0**-106, 11 * 2.0**-106)


def table(key: str, part: str) -> tuple:
    """The coefficient table of a fit's R (``part`` "R") or T₁ ("T"): ``UNIFORM_<R|T>_<KEY>``.

    >>> [c.table for c in table("moment:outer:far", "R")][:1], len(table("force:inner", "T"))
    (['UNIFORM_R_MOMENT_OUTER_FAR'], 11)
    """
    r, t = coefficients(key)
    return coefficient_table(f"UNIFORM_{part}_{key.replace(':', '_').upper()}", r if part == "R" else t)


def table_notes() -> dict[str, str]:
    """One comment line per coefficient table of the uniform kernels (and the logarithm's)."""
    out = {logarithm.TABLE: f"ln(1 + f) = f - s(f - z P(z)), s = f/(2 + f), z = s^2: P, minimax of degree {logarithm.NTERMS - 1}"}
    for key in uniform_fits.SPECS:
        r, t = coefficients(key)
        out[table(key, "R")[0].table] = f"{key}: R(z), z = m1 - 1/2 (or 1/8 - 1/k^2); entries r0_hi, r0_lo, r_1, ..., r_{len(r) - 2}"
        if t:
            out[table(key, "T")[0].table] = f"{key}: T1(z); entries t_0, ..., t_{len(t) - 1}"
    return out


def _selected(a: tuple, b: tuple) -> tuple:
    """Coefficients a on k ≤ 1, b on k > 1 (selections; the shorter padded with zeros)."""
    n = max(len(a), len(b))
    a, b = tuple(a) + (Const(0.0),) * (n - len(a)), tuple(b) + (Const(0.0),) * (n - len(b))
    return tuple(x if x.value == y.value else where(Var("k") <= 1.0, x, y) for x, y in zip(a, b))


def _value(name: str) -> list[tuple[str, Node]]:
    """G = R − L·(m₁·T₁) and the value w(k)·G for ``name`` (output ``b<tag>``); for M on k > 2 the
    far polynomial P(1/8 − mq), M = P·u, and on 1 < k ≤ 2 M = H·k (H = G·m = M/k, :data:`.uniform_fits.SPECS`).

    R and T₁ take each coefficient by a selection between the sides' fits; for M, which also
    evaluates its far polynomial in every lane, each side's R and T₁ are evaluated apart and the
    values selected (two selections instead of one per coefficient: the cheaper in the vectorised
    loop there, the same operations on either side)."""
    tag = TAGS[name]
    (ri, ti), (ro, to) = ((table(_key(name, side), "R"), table(_key(name, side), "T")) for side in ("inner", "outer"))
    G, k, u = Var(f"g{tag}"), Var("k"), Var("u")
    body, z, w = [], Var("z"), Var("w")

    def t_poly(c):
        even, odd = horner2(c, z, w)
        return even if odd is None else even + z * odd

    if name == "moment":
        R = where(k <= 1.0, poly_nodes(ri, z, w), poly_nodes(ro, z, w))
        T1 = where(k <= 1.0, t_poly(ti), t_poly(to))
    else:
        R, T1 = poly_nodes(_selected(ri, ro), z, w), t_poly(_selected(ti, to))
    body += [(f"r{tag}", R), (f"t{tag}", T1), (f"g{tag}", Var(f"r{tag}") - Var("L") * (Var("m1") * Var(f"t{tag}")))]
    if name == "moment":
        rf = table("moment:outer:far", "R")
        body += [("zf", 0.125 - Var("mq")), ("wf", Var("zf") * Var("zf")), ("pf", poly_nodes(rf, Var("zf"), Var("wf")))]
        weighted = where(k <= 1.0, G, where(Var("kc") <= 2.0, G * k, Var("pf") * u))
    else:
        weighted = {"force": where(k <= 1.0, k * G, G), "moment_about_ic": where(k <= 1.0, G, G * k)}[name]
    return body + [(f"b{tag}", weighted)]


def program(names: tuple[str, ...]) -> Program:
    """The branch-free program of ``names`` for every k ≥ 0 (ln a macro: :func:`.straight_line.expand`).

    The prefix k → u, kc, q, mq, the compensated m₁ on k > 1 (ql … c1), m₁, ln m₁, z, w is
    shared; then per quantity R, T₁, G = R − ln(m₁)·m₁·T₁ and the weighted value:

    >>> prog = program(("force",))
    >>> prog.inputs, prog.outputs
    (('k',), ('bf',))
    >>> [name for name, _ in prog.body][9:]
    ['m1', 'L', 'z', 'w', 'rf', 'tf', 'gf', 'bf']
    >>> for line in scalar_lines(prog.body[9:10] + prog.body[-2:]):
    ...     print(line)
    m1 = ((1.0 - k) * (1.0 + k) if k <= 1.0 else t1 + c1)
    gf = rf - (L * (m1 * tf))
    bf = (k * gf if k <= 1.0 else gf)
    """
    body = _m1_prefix()
    for nm in names:
        body += _value(nm)
    assigned = [n for n, _ in body]
    if len(set(assigned)) != len(assigned):
        raise DerivationError(f"a name is assigned twice: {sorted(n for n in assigned if assigned.count(n) > 1)}")
    return Program(("k",), tuple(body), tuple(f"b{TAGS[nm]}" for nm in names))


def _expanded(prog: Program) -> Program:
    return expand(prog, {"log": logarithm.log_statements})


def twin_pieces(names: tuple[str, ...]) -> list[tuple[str, Program]]:
    """(NumPy mask, program) of each piece of the NumPy twin: k ≤ 1, 1 < k ≤ 2, 2 < k ≤ K_BIG,
    beyond (inf, NaN).

    >>> [mask for mask, _ in twin_pieces(("force",))]
    ['k <= 1.0', '(k > 1.0) & (k <= 2.0)', '(k > 2.0) & (k <= 4294967296.0)', '~(k <= 4294967296.0)']

    The committed twins: F(0) = 0, F(∞) = 1, M(∞) = 0, and M(0) = 2/3, F(1) = 8/(3π),
    M(1) = 8/(9π) correctly rounded:

    >>> import numpy as np
    >>> mod = twin_module(NUMERIC_PATH.read_text(encoding="utf-8"))
    >>> F, M = (x.tolist() for x in mod.friction_array(np.array([0.0, 1.0, math.inf])))
    >>> F[0], F[2], M[2]
    (0.0, 1.0, 0.0)
    >>> with mpmath.workdps(30):
    ...     M[0] == float(mpmath.mpf(2) / 3), F[1] == float(8 / (3 * mpmath.pi)), M[1] == float(8 / (9 * mpmath.pi))
    (True, True, True)
    """
    prog = program(names)
    up_ = math.nextafter
    return [("k <= 1.0", _expanded(specialize(prog, {"k": (0.0, 1.0)}))),
            ("(k > 1.0) & (k <= 2.0)", _expanded(specialize(prog, {"k": (up_(1.0, 2.0), 2.0)}))),
            (f"(k > 2.0) & (k <= {K_BIG!r})", _expanded(specialize(prog, {"k": (up_(2.0, 3.0), K_BIG)}))),
            (f"~(k <= {K_BIG!r})", _expanded(specialize(prog, {"k": (up_(K_BIG, math.inf), math.inf)})))]


# ================================================================ the error budget ==============

def _m1_cover() -> list[tuple[float, float]]:
    """Boxes of m₁ ∈ [2⁻⁵³, 1] (the values of m₁ at floats k ≠ 1), geometric."""
    pts = floats_between(2.0**-53, 1.0, 700)
    return list(zip(pts[:-1], pts[1:]))


def _k_cover(side: str) -> list[tuple[float, float]]:
    """Boxes of k: [2^-1022, 1 − 2⁻⁵³] (inner) or [1 + 2⁻⁵², K_BIG] (outer), fine near 1, cut at
    k = 2 (where m₁'s formula changes)."""
    if side == "inner":
        pts = sorted(set(floats_between(2.0**-1022, 0.5, 200) + [1.0 - x for x in floats_between(2.0**-53, 0.5, 400)]))
        return list(zip(pts[:-1], pts[1:]))
    near = [1.0 + x for x in floats_between(2.0**-52, 1.0, 400)]
    far = floats_between(math.nextafter(2.0, 3.0), K_BIG, 300)
    return list(zip(near[:-1], near[1:])) + list(zip(far[:-1], far[1:]))


@lru_cache(maxsize=None)
def _prefix_errors(part: str) -> tuple[tuple[tuple[float, float, float], ...], float, float]:
    """(((m₁ lo, m₁ hi, absolute error of the computed m₁) per box of k, sorted), ρ of u = 1/k,
    ρ of mq = 1/k²) over every float k of ``part``: "inner" (k < 1), "outer" (1 < k ≤ K_BIG),
    "near" (1 < k ≤ 2), "far" (2 < k ≤ K_BIG)."""
    prefix = _m1_prefix()
    prog = Program(("k",), tuple(prefix[:prefix.index(next(st for st in prefix if st[0] == "m1")) + 1]),
                   ("m1", "u", "mq"))
    boxes = _k_cover("inner" if part == "inner" else "outer")
    if part == "near":
        boxes = [b for b in boxes if b[1] <= 2.0]
    elif part == "far":
        boxes = [b for b in boxes if b[0] > 2.0]
    rows, ru, rq = [], 0.0, 0.0
    for lo, hi in boxes:
        if 1.0 < lo:   # the compensated m₁ (COMPENSATED_M1), m₁ increasing in k
            m_lo, m_hi = (float(1 - 1 / Fraction(x) ** 2) for x in (lo, hi))
            rel, ab = COMPENSATED_M1
            err = add_up(mul_up(rel, up(m_hi)), ab, mul_up(U_, 1.0 + 2 * U_) if hi * hi >= 2.0**52 else 0.0)
            rows.append((down(m_lo), up(m_hi), err))
            b = analyse(Program(("k",), tuple(prefix[:4]), ("u", "mq")), {"k": Interval(lo, hi)})
        else:
            b = analyse(specialize(prog, {"k": (lo, hi)}), {"k": Interval(lo, hi)})
            rows.append((b["m1"].value.lo, b["m1"].value.hi, b["m1"].abs))
        ru, rq = max(ru, b["u"].rel), max(rq, b["mq"].rel)
    return tuple(sorted(rows)), ru, rq


def _m1_error(rows, lo: float, hi: float) -> float:
    """The largest absolute error of the computed m₁ where the exact m₁ is in [lo, hi]."""
    return max((e for a, b, e in rows if a <= hi and b >= lo), default=0.0)


def _g_program(name: str, side: str, L: Node | None = None) -> Program:
    """m₁ → G for one side (its coefficients), L = ln m₁ (or the given node)."""
    head = [("L", log(Var("m1")) if L is None else L), ("z", Var("m1") - 0.5), ("w", Var("z") * Var("z"))]
    value = _value(name)
    upto = [n for n, _ in value].index(f"g{TAGS[name]}") + 1
    prog = Program(("m1", "k"), tuple(head + value[:upto]), (f"g{TAGS[name]}",))
    return specialize(prog, {"k": (0.0, 1.0) if side == "inner" else (2.0, 2.0)})


def _g_bound(name: str, side: str, rows, m1_max: float = 1.0) -> float:
    """The relative bound of the computed G (or H) over every m₁ ≤ ``m1_max`` of the side (the
    ends included), the computed m₁ off by at most :func:`_m1_error` (``rows``: :func:`_prefix_errors`)."""
    out = f"g{TAGS[name]}"
    prog = _g_program(name, side)
    k_in = {"k": Interval(1.0, 1.0) if side == "inner" else Interval(2.0, 2.0)}
    worst = 0.0
    for lo, hi in _m1_cover():
        if lo >= m1_max:
            break
        hi = min(hi, m1_max)
        dm = _m1_error(rows, lo, hi)
        box = Interval(down(lo - dm), min(1.0, up(hi + dm)))
        b = analyse(prog, {"m1": box, **k_in}, logarithm.CALLS)[out]
        _, slope = slopes(prog, {"m1": box, **k_in}, "m1", logarithm.CALLS)[out]
        err = add_up(b.abs, mul_up(slope.mag(), dm))
        worst = max(worst, div_up(err, down(b.value.mig() - err)))
    # m1 = 0 (k = 1: ln is taken of 1) and m1 = 1 (k → 0 and beyond K_BIG, where the exact m1 is
    # 1 − 1/k² ≥ 1 − 2⁻⁶⁴): the program at the point, and the slope times the deviation
    ends = _g_program(name, side, Const(0.0))
    for m1, dev in ((0.0, 0.0), (1.0, 2.0**-64)) if m1_max == 1.0 else ((0.0, 0.0),):
        b = analyse(ends, {"m1": Interval(m1, m1), **k_in})[out]
        extra = 0.0
        if dev:
            _, slope = slopes(prog, {"m1": Interval(1.0 - 2.0**-60, 1.0), **k_in}, "m1", logarithm.CALLS)[out]
            extra = mul_up(slope.mag(), dev)
        worst = max(worst, div_up(add_up(b.abs, extra), down(b.value.mig() - b.abs)))
    return worst


def _far_bound(rq: float) -> float:
    """The relative bound of the computed far polynomial P(1/8 − mq) of M (k > 2) over every
    mq = 1/k² ∈ (0, 1/4], mq computed with relative error ``rq``; beyond K_BIG mq = 2⁻⁶⁴ stands
    for 1/k² ∈ [0, 2⁻⁶⁴]."""
    body = [st for st in _value("moment") if st[0] in ("zf", "wf", "pf")]
    prog = Program(("mq",), tuple(body), ("pf",))
    pts = floats_between(2.0**-64, 0.25, 300)
    worst = 0.0
    for lo, hi in zip(pts[:-1], pts[1:]):
        dm = mul_up(rq, hi)
        box = Interval(down(lo - dm), up(hi + dm))
        b = analyse(prog, {"mq": box})["pf"]
        _, slope = slopes(prog, {"mq": box}, "mq")["pf"]
        err = add_up(b.abs, mul_up(slope.mag(), dm))
        worst = max(worst, div_up(err, down(b.value.mig() - err)))
    b = analyse(prog, {"mq": Interval(2.0**-64, 2.0**-64)})["pf"]
    _, slope = slopes(prog, {"mq": Interval(0.0, 2.0**-64)}, "mq")["pf"]
    err = add_up(b.abs, mul_up(slope.mag(), 2.0**-64))
    return max(worst, div_up(err, down(b.value.mig() - err)))


def _weighted(rho: float, rw: float) -> float:
    """ρ of fl(x·w) for x with ρ and w with rw: (1 + ρ)(1 + rw)(1 + u) − 1, rounded up."""
    return add_up(rho, rw, U_, mul_up(rho, add_up(rw, U_, mul_up(rw, U_))), mul_up(rw, U_))


def domains(name: str) -> list[tuple[str, float, float]]:
    """(label, lo, hi) of the ranges of k with their own bound: k ≤ 1, k > 1 (M: 1 < k ≤ 2, k > 2)."""
    if name == "moment":
        return [("[0, 1]", 0.0, 1.0), ("(1, 2]", 1.0, 2.0), ("(2, inf]", 2.0, math.inf)]
    return [("[0, 1]", 0.0, 1.0), ("(1, inf]", 1.0, math.inf)]


@lru_cache(maxsize=None)
def evaluation_bound(name: str) -> dict:
    """A-priori bounds in ulps of the float64 program of ``name`` against its exact-arithmetic twin,
    {label of :func:`domains`: bound where the value is normal, "subnormal": the absolute bound,
    in units of 2^-1074, where it may be subnormal (F for k < 2^-1022, M for k ≳ 2^1020): 1/2 for
    the last rounding, the relative part at most bound/2 there}.

    Stage 1: the absolute error of m₁, ρ of u = 1/k and of mq = 1/k² over boxes of k
    (:func:`_prefix_errors`).  Stage 2: G on boxes of m₁: its rounding for the computed m₁ as input
    (ln by :func:`.logarithm.log_rule`) plus max|∂G/∂m₁|·δm₁ (:func:`.rounding.slopes`), the ends
    m₁ = 0 and 1 by themselves (:func:`_g_bound`); M's far polynomial on boxes of mq
    (:func:`_far_bound`).  Stage 3: the weight k (exact) or u (computed), one rounding.

    >>> {key: round(v, 2) for key, v in evaluation_bound("force").items()}   # subnormal: 1/2 + 6.54/2
    {'[0, 1]': 6.54, '(1, inf]': 4.4, 'subnormal': 3.77}
    """
    rows, _, _ = _prefix_errors("inner")
    inner = _g_bound(name, "inner", rows)
    out = {"[0, 1]": ulps(_weighted(inner, 0.0) if name == "force" else inner)}
    if name == "moment":
        rows, _, _ = _prefix_errors("near")
        out["(1, 2]"] = ulps(_weighted(_g_bound(name, "outer", rows, 0.75), 0.0))
        _, ru, rq = _prefix_errors("far")
        out["(2, inf]"] = ulps(_weighted(_far_bound(rq), ru))
    else:
        rows, _, _ = _prefix_errors("outer")
        outer = _g_bound(name, "outer", rows)
        out["(1, inf]"] = ulps(_weighted(outer, 0.0) if name == "moment_about_ic" else outer)
    out["subnormal"] = 0.5 + max(out.values()) / 2 if name in ("force", "moment") else 0.0
    return out


U_ = 2.0**-53


# ================================================================ measured accuracy ==============

def sample_points(n: int = 1200) -> list[float]:
    """Machine-independent points: n log-uniform k in [2^-60, 2^60] (exact arithmetic, rounded
    once), k = 1 ± j ulp and 1 ± 2^-j, the ends of the old series pieces, K_BIG, powers of 2."""
    with mpmath.workdps(30):
        lo, hi = mpmath.log(2) * -60, mpmath.log(2) * 60
        ks = [float(mpmath.exp(lo + (hi - lo) * (i + mpmath.mpf(1) / 3) / n)) for i in range(n)]
    ks += [1.0 + j * 2.0**-52 for j in range(1, 6)] + [1.0 - j * 2.0**-53 for j in range(1, 6)]
    ks += [1.0 + 2.0**-j for j in range(1, 53, 2)] + [1.0 - 2.0**-j for j in range(1, 54, 2)]
    ks += [0.85, 1.2, math.nextafter(K_BIG, 0), K_BIG, math.nextafter(K_BIG, math.inf)]
    ks += [2.0**j for j in range(-1074, 1024, 53)] + [DMAX, 0.0, 1.0, math.inf]
    return sorted(set(ks))


@lru_cache(maxsize=None)
def _series(name: str) -> tuple[tuple, tuple]:
    """The first four Taylor coefficients of branch/w in k² and in 1/k² (exact, rounded to 50 digits)."""
    out = []
    for side in ("inner", "outer"):
        w = uniform_fits.weight(name, side)
        expr = contact.branches(name, "uniform")[0 if side == "inner" else 1] / w
        out.append(tuple(mpmath.mpf(sp.N(c, 50)) for c in parameter_series(expr, side, 8)[:4]))
    return out[0], out[1]


def reference(name: str, x: float) -> mpmath.mpf:
    """The law at the float x to 40 digits: the closed forms at 50 + 4|log10 x| digits (they
    cancel like x^±4) for 2^-30 ≤ x ≤ 2^30, else w(k)·(four terms of the series in k^±2, the next
    below 2^-240 of the value); 0 and inf by their limits.

    F(1) = 8/(3π), M(0) = 2/3, M(1) = 8/(9π) (uniform pressure), and the limits at k = ∞:

    >>> with mpmath.workdps(40):
    ...     [mpmath.almosteq(reference(name, x), exact, 10**-39) for name, x, exact in
    ...      (("force", 1.0, 8 / (3 * mpmath.pi)), ("moment", 0.0, mpmath.mpf(2) / 3),
    ...       ("moment", 1.0, 8 / (9 * mpmath.pi)))]
    [True, True, True]
    >>> reference("force", math.inf), reference("moment", math.inf), reference("moment_about_ic", math.inf)
    (mpf('1.0'), mpf('0.0'), mpf('+inf'))
    """
    if x == math.inf:
        return {"force": mpmath.mpf(1), "moment": mpmath.mpf(0), "moment_about_ic": mpmath.inf}[name]
    with mpmath.workdps(50):
        xm = mpmath.mpf(x)
        if x < 2.0**-30 or x > 2.0**30:
            side = "inner" if x < 1 else "outer"
            c = _series(name)[0 if side == "inner" else 1]
            p = xm * xm if side == "inner" else 1 / (xm * xm)
            w = sp.lambdify(k, uniform_fits.weight(name, side), "mpmath")(xm)  # 1, k (k = 0 too) or 1/k (k > 1)
            return +(w * (c[0] + p * (c[1] + p * (c[2] + p * c[3]))))
    X = mpmath_law(name)
    with mpmath.workdps(50 + abs(math.frexp(x)[1]) * 6 // 5):  # 4|log10 x| digits (exact exponent)
        return +X(mpmath.mpf(x))


@lru_cache(maxsize=None)
def _references(name: str) -> tuple:
    return tuple(reference(name, x) for x in sample_points())


def measured(body_text: str) -> dict:
    """{name: {label of :func:`domains`: (peak ulp, rms ulp, points)}} of the NumPy twins in ``body_text``
    on :func:`sample_points` against :func:`reference`.

    The references at 1309 points take fifteen seconds: shown, not run.  The committed kernels'
    peaks for the moment:

    >>> meas = measured(NUMERIC_PATH.read_text(encoding="utf-8"))                  # doctest: +SKIP
    >>> {label: f"{peak:.2f}" for label, (peak, _, _) in meas["moment"].items()}   # doctest: +SKIP
    {'[0, 1]': '1.50', '(1, 2]': '1.05', '(2, inf]': '1.57'}
    """
    import numpy as np

    mod = twin_module(body_text)
    ks = np.array(sample_points())
    out = {}
    for name in QUANTITIES:
        with np.errstate(all="ignore"):
            vals = getattr(mod, f"{name}_array")(ks)[0]
        errs: dict[str, list] = {label: [] for label, _, _ in domains(name)}
        for kk, v, ref in zip(ks.tolist(), vals.tolist(), _references(name)):
            label = next(lb for lb, lo, hi in domains(name) if (lo < kk or lo == 0.0) and kk <= hi)
            errs[label].append(ulp_error(v, ref))
        out[name] = {p: (max(e), math.sqrt(sum(x * x for x in e) / len(e)), len(e)) for p, e in errs.items()}
    return out


_FORMS = {("force", "[0, 1]"): ("k G", "force:inner"), ("force", "(1, inf]"): ("G", "force:inner"),
          ("moment", "[0, 1]"): ("G", "moment:inner"), ("moment", "(1, 2]"): ("k H", "moment:outer"),
          ("moment", "(2, inf]"): ("P/k", "moment:outer:far"),
          ("moment_about_ic", "[0, 1]"): ("G", "moment_about_ic:inner"),
          ("moment_about_ic", "(1, inf]"): ("k G", "moment_about_ic:outer")}


def accuracy_table(meas: dict) -> list[str]:
    """The header table: per quantity and range of k, the form and fit, the model error and the
    a-priori evaluation bound (ulps), and the measured peak and rms ulp error of ``meas``.

    With nothing measured (zeros), the columns of the budget:

    >>> zeros = {name: {label: (0.0, 0.0, 0) for label, _, _ in domains(name)} for name in QUANTITIES}
    >>> for row in accuracy_table(zeros):
    ...     print(row)
    quantity         k         form, fit (degree of R, T1)          model  bound  peak  rms
    ---------------  --------  -----------------------------------  -----  -----  ----  ----
    force            [0, 1]    k G, force:inner (11, 10)             0.08   6.54  0.00  0.00
    force            (1, inf]  G, force:inner (11, 10)               0.08   4.40  0.00  0.00
    moment           [0, 1]    G, moment:inner (10, 9)               0.20   7.58  0.00  0.00
    moment           (1, 2]    k H, moment:outer (10, 9)             0.19  19.67  0.00  0.00
    moment           (2, inf]  P/k, moment:outer:far (11, -)         0.08   3.10  0.00  0.00
    moment_about_ic  [0, 1]    G, moment_about_ic:inner (10, 9)      0.11   6.80  0.00  0.00
    moment_about_ic  (1, inf]  k G, moment_about_ic:outer (10, 9)    0.05   3.76  0.00  0.00
    <BLANKLINE>
    ln: the straight-line logarithm of generate/logarithm.py, a-priori relative bound 3.93 ulp

    With the committed kernels measured (fifteen seconds: shown, not run), the table of their
    file's header:

    >>> rows = accuracy_table(measured(NUMERIC_PATH.read_text(encoding="utf-8")))           # doctest: +SKIP
    >>> all("    " + row in NUMERIC_PATH.read_text(encoding="utf-8") for row in rows if row)  # doctest: +SKIP
    True
    """
    rows = ["quantity         k         form, fit (degree of R, T1)          model  bound  peak  rms",
            "---------------  --------  -----------------------------------  -----  -----  ----  ----"]
    for name in QUANTITIES:
        b = evaluation_bound(name)
        for label, _, _ in domains(name):
            form, key = _FORMS[name, label]
            n, _, t, (val, _) = _uniform_kernel_data.FITS[key]
            peak, rms, _ = meas[name][label]
            fit = f"{form}, {key} ({n}, {n - 1})" if t else f"{form}, {key} ({n}, -)"
            rows.append(f"{name:16s} {label:9s} {fit:36s} {abs(float(val)) * 2**53:5.2f}  {b[label]:5.2f}  "
                        f"{peak:4.2f}  {rms:4.2f}")
    return rows + ["", f"ln: the straight-line logarithm of generate/logarithm.py, a-priori relative bound "
                   f"{logarithm.relative_bound() * 2**53:.2f} ulp"]


# ================================================================ the text ======================

HEADER = '''"""Generated by ``contensou-sym regenerate`` from contensou_sym.generate.uniform_kernels; DO NOT EDIT.

The uniform-pressure law (contact.force/moment/moment_about_ic, pressure="uniform") in float64:
q = w(k) G(m1), m1 = 1 - m (m = k^2 on k <= 1, 1/k^2 on k > 1), G = R(z) - ln(m1) m1 T1(z),
z = m1 - 1/2, R and T1 fitted polynomials (uniform_kernels.py: fits, error budget), ln a
straight-line program (no libm); M on 1 < k <= 2 as k H with H = G m in that form, on k > 2
as P(1/8 - m)/k.  ``*_loop`` (numba) and ``*_array`` (NumPy twins) give the same numbers bit for
bit.

Accuracy, in ulps of the exact value (relative bound x 2^53): model error (located maximum of
|G~/G - 1| with the float64 coefficients, 50 digits), a-priori evaluation bound, and the error
measured against the closed forms (series beyond 2^+-30) at 40 digits on %(npoints)d
machine-independent points:

%(table)s

Also: the series in k^2 and 1/k^2 (exact coefficients rounded once) and the thresholds of the
sliding-spinning disk (numeric/disk.py).
"""
# fmt: off
# ruff: noqa
import math

import numpy

from ._kernels import dekker_product_error, jit, product_error
'''


def _series_lines() -> list[str]:
    """The series in k² (small k) and 1/k² (large k), the values at k = 1 and the disk's thresholds."""
    small_k, large_k = sp.Rational(17, 20), sp.Rational(6, 5)
    lines = [f"SMALL_K, LARGE_K = {float(small_k)!r}, {float(large_k)!r}  # the disk's series below and above", ""]
    nser = 100
    small = {"force": (branches("force")[0] / k, "inner"), "moment": (branches("moment")[0], "inner"),
             "moment_about_ic": (branches("moment_about_ic")[0], "inner")}
    big = {"force": (branches("force")[1], "outer"), "moment": (branches("moment")[1] * k, "outer"),
           "moment_about_ic": (branches("moment_about_ic")[1] / k, "outer")}
    for name in contact.QUANTITIES:
        for tag, (expr, side) in (("SMALL", small[name]), ("LARGE", big[name])):
            coeffs = parameter_series(expr, side, nser)
            lines.append(f"{name.upper()}_{tag} = ({', '.join(repr(float(c)) for c in coeffs)},)")
    L = limits("uniform")
    lines += ["", *(f"{name.upper()}_AT_ONE = {float(L[key])!r}  # {L[key]}" for name, key in
                    (("force", "F1"), ("moment", "M1"), ("moment_about_ic", "Mh1")))]
    lines.append("")
    for pressure in ("uniform", "hertz"):
        Lp = limits(pressure)
        lo_p, hi_p = disk_thresholds(pressure)
        vals = {"M0": Lp["M0"], "F_inf": Lp["F_inf"], "kM_inf": Lp["kM_inf"], "kappa2_spin_first": lo_p,
                "kappa2_slide_first": hi_p}
        body = ", ".join(f'"{key}": {float(v)!r}' for key, v in vals.items())
        lines.append(f"DISK_{pressure.upper()} = {{{body}}}  # " + ", ".join(f"{key} = {v}" for key, v in vals.items()))
    lo, hi = disk_thresholds("uniform")
    lines += ["", f"KAPPA2_SPIN_FIRST = {float(lo)!r}  # {lo}: kappa2 at or below: k -> inf at the stop",
              f"KAPPA2_SLIDE_FIRST = {float(hi)!r}  # {hi}: kappa2 at or above: k -> 0 at the stop", ""]
    return lines


def _body() -> list[str]:
    lines: list[str] = []
    used = tables(_expanded(program(names)).body for _, names, _ in FUNCTIONS)
    lines += [""] + table_lines(used, table_notes())
    for fname, names, doc in FUNCTIONS:
        prog = _expanded(program(names))
        lines += ["", ""] + loop_lines(fname, len(names), doc, scalar_lines(prog.body, "        "), prog.outputs)
        lines += ["", ""] + twin_lines(fname, twin_pieces(names), len(names), doc)
    return lines + ["", ""] + _series_lines()


def numeric_source() -> str:
    """Text of ``numeric/_uniform_generated.py``.

    A minute (it locates the fits' maxima again and measures): shown, not run.

    >>> numeric_source() == NUMERIC_PATH.read_text(encoding="utf-8")          # doctest: +SKIP
    True
    """
    if not uniform_fits.force_is_one_function():
        raise DerivationError("F/k on k <= 1 and F on k > 1 are not one function of m")
    if not logarithm.model_holds():
        raise DerivationError("the logarithm's polynomial is too short")
    problems = data_problems()
    if problems:
        raise DerivationError("; ".join(problems))
    body = _body()
    imports = HEADER.split('"""\n# fmt: off\n', 1)[1]
    meas = measured("# fmt: off\n" + imports + "\n".join(body) + "\n")
    table = "\n".join("    " + row for row in accuracy_table(meas))
    return HEADER % {"table": table, "npoints": len(sample_points())} + "\n".join(body) + "\n"


def main(argv: list[str] | None = None) -> int:
    """``python -m contensou_sym.generate.uniform_kernels [--numeric-only]``: refit, write both files."""
    import argparse
    import importlib

    ap = argparse.ArgumentParser(description=main.__doc__)
    ap.add_argument("--numeric-only", action="store_true", help="only rewrite the kernels")
    ap.add_argument("--only", nargs="*", help="refit only these keys (keep the committed others)")
    args = ap.parse_args(argv)
    if not args.numeric_only:
        DATA_PATH.write_text(data_source(fit_data(args.only)), encoding="utf-8")
        importlib.reload(_uniform_kernel_data)
        evaluation_bound.cache_clear()
    NUMERIC_PATH.write_text(numeric_source(), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
