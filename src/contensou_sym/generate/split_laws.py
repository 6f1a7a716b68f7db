"""The committed split ladder: its data, the check of that data, and its float64 kernels.

The split laws of :mod:`contensou_sym.derive.split_ladder` as committed in
:mod:`._split_ladder_data` (free coefficients, the located maximum of each and its proved
enclosure), read back (:func:`split_ladder`), re-checked without refitting (:func:`data_problems`), and printed as
branch-free float64 kernels: the exact polynomial on k ≤ 1, Horner in z = y − 1/2 on k > 1, fused
F-and-M pairs for the degrees ``numeric.law(tol)`` picks (:func:`numeric_source`:
``numeric/_split_laws_generated.py``).  ``python -m contensou_sym.generate.split_laws`` refits
(Remez, a few minutes) and writes both files.
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache
from pathlib import Path
from typing import Sequence

import mpmath
import sympy as sp

from ..derive import contact, pade
from ..derive.calculus import DerivationError, is_zero
from ..derive.pade import QUANTITY_NAMES
from ..derive.split_ladder import (DEGREES, SplitLaw, certify, fit_all, law_from_free, mp_coeffs,
                                   relative_error)
from . import _split_ladder_data
from .friction_kernels import FUNCTIONS, TAGS, inner_program, outer_program, plain_inner
from .friction_kernels import table_notes as friction_table_notes
from .ladder_laws import float_up, proved_row_problems
from .stable_forms import inner_form
from .straight_line import (Node, Program, Var, array_lines, coefficient_table, horner2, maximum, minimum, scalar_lines,
                            sqrt, table_lines, tables, where)

__all__ = ["split_law", "split_ladder", "proved_max_error", "data_source", "committed_data_source", "data_problems",
           "centred_coeffs", "pairs", "numeric_source", "main", "CENTRE"]


DATA_PATH = Path(__file__).with_name("_split_ladder_data.py")


def data_source(data: dict, proved: dict | None = None) -> str:
    """Text of :mod:`contensou_sym._split_ladder_data`: the fits ``data`` and their ``proved`` enclosures.

    The force's law of degree 6: its one free coefficient a_5, its measured maximum relative
    error −2.73e-4 (at y = 0.588), and the proved enclosure of |error|, which holds it:

    >>> key = "force:6"
    >>> text = data_source({key: _split_ladder_data.SPLIT[key]}, {key: _split_ladder_data.PROVED[key]})
    >>> print(text[text.index("SPLIT = {"):].strip())
    SPLIT = {
        'force:6': (('1.38050187698237036055379523308e-1',), ('-0.00027305125394090638373', '0.5877...')),
    }
    <BLANKLINE>
    PROVED = {
        'force:6': ('0.00027305125394054', '0.00027305125395295', (('1.2360220', '1.2360417'), ...)),
    }
    """
    lines = ['"""The committed split ladder (generated: ``python -m contensou_sym.generate.split_laws``; do not edit).',
             "",
             "SPLIT   {'quantity:degree': (a_5 … a_{d−1} (30 digits), (signed max relative error over",
             "        k ∈ (1, ∞], y = sqrt(1 − 1/k²) where it occurs) (20 digits))}; the other coefficients",
             "        are re-derived exactly (split_ladder.law_from_free); the maximum is measured (a dense",
             "        grid, the extrema refined by a root finder), not proved",
             "PROVED  {'quantity:degree': (lo, hi, k-intervals)}: lo ≤ max |relative error| over k > 1 ≤ hi,",
             "        enclosed by ball arithmetic (contensou_sym.proofs.ladders; 14 digits, rounded outward),",
             "        and the k-intervals whose union holds every maximiser (8 digits, outward)",
             '"""', "", "SPLIT = {"]
    for key, (free, cert) in data.items():
        lines.append(f"    {key!r}: ({tuple(free)!r}, {tuple(cert)!r}),")
    lines += ["}", "", "PROVED = {"]
    for key, row in (proved or {}).items():
        lines.append(f"    {key!r}: {tuple(row)!r},")
    lines += ["}", ""]
    return "\n".join(lines)


def committed_data_source() -> str:
    """Text of :mod:`contensou_sym._split_ladder_data` for the data it holds (its canonical form).

    >>> committed_data_source() == DATA_PATH.read_text(encoding="utf-8")
    True
    """
    return data_source(_split_ladder_data.SPLIT, getattr(_split_ladder_data, "PROVED", {}))


@lru_cache(maxsize=None)
def split_law(name: str, degree: int) -> SplitLaw | None:
    """The committed split law of ``degree`` (None if not fitted).

    P(y) matches the exact law's Taylor coefficients h_0 … h_4 at y = 0 (k = 1: F(1) = 9π/32) and
    its value at y = 1 (k = ∞): P(1) = F(∞) = 1 for the force, k·M → 1/5 for the moment:

    >>> law = split_law("force", 6)
    >>> law.name, law.coeffs[:5]
    ('split[y^6]', (9*pi/32, 0, 3*pi/64, 0, -9*pi/256))
    >>> sp.simplify(sum(law.coeffs)), sp.simplify(sum(split_law("moment", 6).coeffs))
    (1, 1/5)
    >>> split_law("force", 5) is None
    True
    """
    entry = _split_ladder_data.SPLIT.get(f"{name}:{degree}")
    return None if entry is None else law_from_free(name, degree, entry[0])


def proved_max_error(name: str, degree: int) -> float:
    """The least float64 ≥ the upper end of the ball-arithmetic enclosure (``PROVED``) of the split
    law's max relative error over k > 1: a proved bound.

    >>> e = proved_max_error("force", 6)
    >>> e, Fraction(e) >= Fraction(_split_ladder_data.PROVED["force:6"][1])
    (0.00027305125395295004, True)
    """
    proved = getattr(_split_ladder_data, "PROVED", {}).get(f"{name}:{degree}")
    if proved is None:
        raise DerivationError(f"{name}:split:{degree}: no proved bound (run python -m contensou_sym.proofs.ladders)")
    return float_up(Fraction(proved[1]))


def split_ladder(name: str) -> list[SplitLaw]:
    """Every committed split law for ``name``, by increasing degree.

    >>> [law.degree for law in split_ladder("moment")] == list(range(6, 24))
    True
    >>> split_ladder("torque")
    Traceback (most recent call last):
        ...
    ValueError: quantity must be one of 'force', 'moment', got 'torque'
    """
    pade.check_quantity(name)
    ds = sorted(int(key.split(":")[1]) for key in _split_ladder_data.SPLIT if key.startswith(name + ":"))
    return [split_law(name, d) for d in ds]


def data_problems(dps: int = 40) -> list[str]:
    """Re-certify the committed split ladder without refitting: at the committed y* the relative
    error must equal the committed value and one Newton step on e'(y) = 0 must return y* (18
    digits both); a changed digit of a coefficient or a certificate fails.  The proved enclosure
    of each law must be consistent with its measured maximum (:func:`ladder_laws.proved_row_problems`).

    >>> data_problems()
    []

    For instance the force's law of degree 6: its proved enclosure holds its measured maximum.

    >>> val, _ = _split_ladder_data.SPLIT["force:6"][1]
    >>> lo, hi, _ = _split_ladder_data.PROVED["force:6"]
    >>> Fraction(lo) <= abs(Fraction(val)) <= Fraction(hi)
    True
    """
    problems = []
    tol = mpmath.mpf(10) ** -18
    for key, (free, (val_s, y_s)) in _split_ladder_data.SPLIT.items():
        name, d = key.split(":")
        law = law_from_free(name, int(d), free)
        with mpmath.workdps(dps):
            p = mp_coeffs(law)
            ys, val = mpmath.mpf(y_s), mpmath.mpf(val_s)
            e, de = relative_error(name, p, ys, dps + 20)
            hh = ys * mpmath.mpf(10) ** -12
            d2 = (relative_error(name, p, ys + hh, dps + 20)[1] - relative_error(name, p, ys - hh, dps + 20)[1]) / (2 * hh)
            y_newton = ys - de / d2
            if abs(e - val) > tol * abs(val):
                problems.append(f"SPLIT[{key!r}]: e(y = {y_s}) = {mpmath.nstr(e, 20)}, committed {val_s}")
            if abs(y_newton - ys) > tol * ys:
                problems.append(f"SPLIT[{key!r}]: e' vanishes at y = {mpmath.nstr(y_newton, 20)}, committed {y_s}")
            k_s = mpmath.nstr(1 / mpmath.sqrt((1 - ys) * (1 + ys)), 25)
        problems += proved_row_problems(f"PROVED[{key!r}]", getattr(_split_ladder_data, "PROVED", {}).get(key),
                                        val_s, k_s)
    return problems


# ================================================================ numeric code ==================

# P is evaluated by Horner in z = y − 1/2: the condition number Σ|q_j||z|^j / |P| is ≤ 1.2 on
# [0, 1] for every committed law, against up to 8 (F) and 100 (M) in powers of y, whose
# coefficients alternate and cancel near y = 1 (tests/test_split_ladder.py measures the ulps).
CENTRE = sp.Rational(1, 2)


def centred_coeffs(law: SplitLaw, dps: int = 40) -> list[mpmath.mpf]:
    """Coefficients of P in powers of z = y − CENTRE, at ``dps`` digits (Taylor shift by repeated
    synthetic division of the exact coefficients; the shift is well conditioned, all |·| < 2).

    P(y) = Σ q_j (y − 1/2)^j: at y = 0 it is F(1) = 9π/32, at y = 1 F(∞) = 1:

    >>> q = centred_coeffs(split_law("force", 6))
    >>> len(q), max(abs(x) for x in q) < 2
    (7, True)
    >>> with mpmath.workdps(40):
    ...     p0 = sum(x * mpmath.mpf(-0.5) ** j for j, x in enumerate(q))
    ...     p1 = sum(x * mpmath.mpf(0.5) ** j for j, x in enumerate(q))
    ...     mpmath.almosteq(p0, 9 * mpmath.pi / 32, 10**-35), mpmath.almosteq(p1, 1, 10**-35)
    (True, True)
    """
    with mpmath.workdps(dps + 10):
        c = mp_coeffs(law)
        x0 = mpmath.mpf(str(CENTRE))
        out = []
        for _ in range(len(c)):
            for i in range(len(c) - 2, -1, -1):  # c(y) = (y − x0)·q(y) + r
                c[i] += x0 * c[i + 1]
            out.append(c[0])
            c = c[1:]
        return [+x for x in out]


# y = sqrt((k − 1)(k + 1))·(1/k): k − 1 is exact near k = 1, so y has full relative accuracy there;
# k is clipped at K_CLIP against overflow of (k − 1)(k + 1), and beyond it y = 1 in float64
K_CLIP = 1e150


@lru_cache(maxsize=None)
def _inner(name: str) -> tuple[tuple[str, Node], ...]:
    """The k ≤ 1 polynomial (the exact law there), evaluated at ki = min(k, 1) (so that it never
    overflows beyond k = 1), in its best-conditioned Horner form c·k^j·E(v), v = k² or
    (1 − k)(1 + k) (:func:`contensou_sym.generate.stable_forms.inner_form`, proved equal to the
    branch here); output ``a<tag>``."""
    form = inner_form(name)
    if not is_zero(form.expr() - contact.branches(name)[0]):
        raise DerivationError(f"{name}: the inner form is not the k <= 1 branch")
    return tuple(plain_inner(form, TAGS[name], Var("ki")))


def _prefix() -> list[tuple[str, Node]]:
    """ki = min(k, 1), kc = min(max(k, 1), K_CLIP), u = 1/max(k, 1), y = sqrt((kc − 1)(kc + 1))·u
    (1 beyond K_CLIP), z = y − 1/2, w = z²."""
    k = Var("k")
    kc, u, y, z = (Var(n) for n in ("kc", "u", "y", "z"))
    return [("ki", minimum(k, 1.0)), ("kc", minimum(maximum(k, 1.0), K_CLIP)), ("u", 1.0 / maximum(k, 1.0)),
            ("y", where(k <= K_CLIP, sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)), ("z", y - 0.5), ("w", z * z)]


def _outer(name: str, coeffs: Sequence[float]) -> list[tuple[str, Node]]:
    """F = min(P(z), 1) (F ≤ 1 through the last rounding) or M = P(z)·u, u = 1/k (0 at k = inf);
    P = E(z²) + z·O(z²) (two Horner chains of half the length: the vectorised loop is bound by
    the latency of one chain; measured about 1.35× faster than one chain)."""
    tag = TAGS[name]
    even, odd = horner2(coeffs, Var("z"), Var("w"))
    P = even + Var("z") * odd if odd is not None else even
    value = minimum(Var(f"p{tag}"), 1.0) if name == "force" else Var(f"p{tag}") * Var("u")
    return [(f"p{tag}", P), (f"o{tag}", where(Var("k") <= 1.0, Var(f"a{tag}"), value))]


def table_name(name: str, degree: int) -> str:
    """The coefficient table of the split law of ``degree`` for ``name``: its P in z = y − centre.

    >>> table_name("moment", 12)
    'SPLIT_MOMENT_12'
    """
    return f"SPLIT_{name.upper()}_{degree}"


def table_notes() -> dict[str, str]:
    """One comment line per split law's coefficient table.

    >>> table_notes()["SPLIT_FORCE_6"]
    'force, split law of degree 6: P(z), z = y - 1/2; entries c_0, ..., c_6'
    """
    return {table_name(n, law.degree): f"{n}, split law of degree {law.degree}: P(z), z = y - {CENTRE}; "
                                        f"entries c_0, ..., c_{law.degree}"
            for n in QUANTITY_NAMES for law in split_ladder(n)}


def split_program(parts: Sequence[tuple[str, Sequence[float]]]) -> Program:
    """The branch-free program of split laws (quantity, coefficients in z) sharing y: k ≤ 1 the
    exact polynomial, k > 1 P(y) or P(y)/k, both computed and one selected (so that the loop
    vectorises).  The coefficients are read from the law's table (:func:`table_name`)."""
    body = _prefix()
    for name, _ in parts:
        body += list(_inner(name))
    for name, coeffs in parts:
        body += _outer(name, coefficient_table(table_name(name, len(coeffs) - 1), coeffs))
    return Program(("k",), tuple(body), tuple(f"o{TAGS[name]}" for name, _ in parts))


def _kernel_text(fname: str, prog: Program) -> list[str]:
    """Loop (numba) and array twin of a split-law program: the same operations, the same numbers."""
    outs = ["out"] if len(prog.outputs) == 1 else ["out_f", "out_m"]
    lines = ["", "", "@jit", f"def {fname}_loop(karr, {', '.join(outs)}):  # pragma: no cover - compiled",
             "    bad = 0", "    for i in range(karr.size):", "        k = karr[i]", "        bad += not k >= 0.0",
             *scalar_lines(prog.body, "        "),
             *(f"        {o}[i] = {v}" for o, v in zip(outs, prog.outputs)),
             "    return bad", "", "", f"def {fname}_array(k):", *array_lines(prog.body, "    "),
             f"    return {prog.outputs[0]}" if len(prog.outputs) == 1 else f"    return ({', '.join(prog.outputs)})"]
    return lines


def pairs(rows: Sequence[tuple]) -> list[tuple[int, int]]:
    """(force degree, moment degree) that ``numeric.law(tol)`` can pick together: for each tol at
    which a split law starts to qualify, the least degree of each quantity that qualifies (the
    cost grows with the degree), counting the float64 error as law(tol) does.

    Rows (key, name, quantity, degree, coefficients, max_rel, …): a force law of degree 8 alone
    meets 1e-6, but no moment law does; at 1e-5 the pair is (8, 6), at 1e-4 (6, 6):

    >>> rows = [("", "", "force", 6, (), 1e-4), ("", "", "force", 8, (), 1e-6), ("", "", "moment", 6, (), 1e-5)]
    >>> pairs(rows)
    [(8, 6), (6, 6)]

    The committed ladder's pairs, from the most accurate down:

    >>> from contensou_sym.numeric import _split_laws_generated as generated
    >>> found = pairs(generated.LAWS)
    >>> found == list(generated.PAIRS), found[:2], found[-2:]
    (True, [(22, 23), (21, 23)], [(6, 7), (6, 6)])
    """
    from ..numeric.laws import SPLIT_FLOAT64_REL

    errs = {q: sorted((err + SPLIT_FLOAT64_REL, d) for _, _, qq, d, _, err, *_ in rows if qq == q)
            for q in QUANTITY_NAMES}
    out = []
    for tol in sorted(e for q in QUANTITY_NAMES for e, _ in errs[q]):
        df = min((d for e, d in errs["force"] if e <= tol), default=None)
        dm = min((d for e, d in errs["moment"] if e <= tol), default=None)
        if df is not None and dm is not None and (df, dm) not in out:
            out.append((df, dm))
    return out


def numeric_source() -> str:
    """Source of ``numeric/_split_laws_generated.py``: for every split law its kernel (float64
    coefficients of P as literals) and its proved error bound (consumer:
    :mod:`contensou_sym.numeric.laws`).

    >>> numeric_source() == NUMERIC_PATH.read_text(encoding="utf-8")
    True
    """
    head = ['"""Generated from contensou_sym.generate._split_ladder_data by contensou_sym.generate.split_laws.numeric_source(); do not edit.',
            "",
            "LAWS rows: (key, name, quantity, degree, coefficients of P in z = y - centre, max_rel, k_at_max,",
            "centre, proved); the kernel of a law is <key with ':' -> '_'>_loop / _array: k <= 1 the exact",
            "polynomial, k > 1 F = P(y), M = P(y)/k with y = sqrt((k - 1)(k + 1))/k.  max_rel is the upper end",
            "of the ball-arithmetic enclosure of the law's max relative error (PROVED), rounded up; k_at_max",
            "the measured argmax; proved: max_rel is a proved bound.",
            "PAIRS: (force degree, moment degree) with a kernel friction_split_<df>_<dm>_loop(k, out_f, out_m)",
            "/ _array(k) -> (F, M) computing y once.",
            '"""', "# fmt: off", "# ruff: noqa", "import math", "", "import numpy", "", "from ._kernels import jit"]
    laws = ["LAWS = ("]
    body: list[str] = []
    programs: list[tuple[str, Program]] = []
    rows = []
    coeffs_of = {}
    for name in QUANTITY_NAMES:
        for law in split_ladder(name):
            key = f"{name}:split:{law.degree}"
            _val, ys = _split_ladder_data.SPLIT[f"{name}:{law.degree}"][1]
            coeffs = tuple(float(c) for c in centred_coeffs(law))
            with mpmath.workdps(30):
                y = mpmath.mpf(ys)
                kmax = float(1 / mpmath.sqrt((1 - y) * (1 + y)))
            row = (key, law.name, name, law.degree, coeffs, proved_max_error(name, law.degree), kmax, float(CENTRE), True)
            rows.append(row)
            coeffs_of[name, law.degree] = coeffs
            laws.append("    " + repr(row).replace(repr(coeffs), table_name(name, law.degree), 1) + ",")
            programs.append((key.replace(":", "_"), split_program([(name, coeffs)])))
    laws.append(")")
    both = pairs(rows)
    laws += ["", f"PAIRS = {tuple(both)!r}"]
    for df, dm in both:
        programs.append((f"friction_split_{df}_{dm}",
                         split_program([("force", coeffs_of["force", df]), ("moment", coeffs_of["moment", dm])])))
    used = tables(prog.body for _, prog in programs)
    # the k <= 1 constants that the exact kernels hold too are imported from them, the rest defined here
    exact = tables(p.body for _, names, _ in FUNCTIONS for p in (inner_program(names), outer_program(names)))
    shared = [t for t in used if exact.get(t) == used[t]]
    head += [f"from ._friction_generated import {', '.join(shared)}", ""] if shared else [""]
    head += table_lines({t: v for t, v in used.items() if t not in shared}, {**friction_table_notes(), **table_notes()})
    for fname, prog in programs:
        body += _kernel_text(fname, prog)
    return "\n".join(head + [""] + laws + body) + "\n"


NUMERIC_PATH = Path(__file__).resolve().parents[1] / "numeric" / "_split_laws_generated.py"


def main(argv: list[str] | None = None) -> int:
    """``python -m contensou_sym.generate.split_laws [--numeric-only | --certify-only]``: refit (Remez, a few
    minutes), certify, write both files."""
    import argparse
    import importlib

    ap = argparse.ArgumentParser(description=main.__doc__)
    ap.add_argument("--numeric-only", action="store_true", help="only rewrite the kernels")
    ap.add_argument("--certify-only", action="store_true", help="keep the fitted coefficients, re-certify")
    args = ap.parse_args(argv)
    if args.certify_only:
        data = {key: (free, certify(law_from_free(key.split(":")[0], int(key.split(":")[1]), free)))
                for key, (free, _) in _split_ladder_data.SPLIT.items() if int(key.split(":")[1]) in DEGREES}
        DATA_PATH.write_text(data_source(data, getattr(_split_ladder_data, "PROVED", {})), encoding="utf-8")
    elif not args.numeric_only:
        DATA_PATH.write_text(data_source(fit_all()), encoding="utf-8")  # new laws: no PROVED table yet
        print("refitted; now run `python -m contensou_sym.proofs.ladders` (the proved bounds), then "
              "`contensou-sym regenerate` (the kernels)")
        return 0
    if not args.numeric_only:
        importlib.reload(_split_ladder_data)
        split_law.cache_clear()
    NUMERIC_PATH.write_text(numeric_source(), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
