"""The committed split ladder: its data, the check of that data, and its float64 kernels.

The split laws of :mod:`contensou_sym.derive.split_ladder` as committed in
:mod:`._split_ladder_data` (free coefficients and the certified maximum of each), read back
(:func:`split_ladder`), re-certified without refitting (:func:`data_problems`), and printed as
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
from ..derive.symbols import k
from . import _split_ladder_data
from .ladder_laws import float_up, proved_row_problems
from .emit import ArrayPrinter, ScalarPrinter, floatify, poly_code
from .stable_forms import VARIABLES, inner_form

__all__ = ["split_law", "split_ladder", "data_source", "committed_data_source", "data_problems",
           "centred_coeffs", "pairs", "numeric_source", "main", "CENTRE"]


DATA_PATH = Path(__file__).with_name("_split_ladder_data.py")


def data_source(data: dict, proved: dict | None = None) -> str:
    """Text of :mod:`contensou_sym._split_ladder_data`: the fits ``data`` and their ``proved`` enclosures."""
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
    return data_source(_split_ladder_data.SPLIT, getattr(_split_ladder_data, "PROVED", {}))


@lru_cache(maxsize=None)
def split_law(name: str, degree: int) -> SplitLaw | None:
    """The committed split law of ``degree`` (None if not fitted)."""
    entry = _split_ladder_data.SPLIT.get(f"{name}:{degree}")
    return None if entry is None else law_from_free(name, degree, entry[0])


def split_ladder(name: str) -> list[SplitLaw]:
    """Every committed split law for ``name``, by increasing degree."""
    pade.check_quantity(name)
    ds = sorted(int(key.split(":")[1]) for key in _split_ladder_data.SPLIT if key.startswith(name + ":"))
    return [split_law(name, d) for d in ds]


def data_problems(dps: int = 40) -> list[str]:
    """Re-certify the committed split ladder without refitting: at the committed y* the relative
    error must equal the committed value and one Newton step on e'(y) = 0 must return y* (18
    digits both); a changed digit of a coefficient or a certificate fails.  The proved enclosure
    of each law must be consistent with its measured maximum (:func:`ladder_laws.proved_row_problems`)."""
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

@lru_cache(maxsize=None)
def _inner_code(name: str, var: str, array: bool) -> tuple[str, str]:
    """(line defining v, the value) of the k ≤ 1 polynomial (the exact law there) in the variable
    ``var`` (min(k, 1), so that it is never evaluated, nor overflows, beyond k = 1), from its
    best-conditioned Horner form c·k^j·E(v), v = k² or (1 − k)(1 + k)
    (:func:`contensou_sym.stable_forms.inner_form`, proved equal to the branch here)."""
    form = inner_form(name)
    if not is_zero(form.expr() - contact.branches(name)[0]):
        raise DerivationError(f"{name}: the inner form is not the k <= 1 branch")
    printer = ArrayPrinter() if array else ScalarPrinter()
    x = sp.Symbol(var)
    expr = floatify(poly_code(form)).subs(k, x)
    return f"{form.var} = {printer.doprint(VARIABLES[form.var].subs(k, x))}", printer.doprint(expr).replace("numpy.", "np.")


def _horner(coeffs: Sequence[float], var: str) -> str:
    out = repr(coeffs[-1])
    for c in reversed(coeffs[:-1]):
        out = f"{c!r} + {var} * ({out})"
    return out


# P is evaluated by Horner in z = y − 1/2: the condition number Σ|q_j||z|^j / |P| is ≤ 1.2 on
# [0, 1] for every committed law, against up to 8 (F) and 100 (M) in powers of y, whose
# coefficients alternate and cancel near y = 1 (tests/test_split_ladder.py measures the ulps).
CENTRE = sp.Rational(1, 2)


def centred_coeffs(law: SplitLaw, dps: int = 40) -> list[mpmath.mpf]:
    """Coefficients of P in powers of z = y − CENTRE, at ``dps`` digits (Taylor shift by repeated
    synthetic division of the exact coefficients; the shift is well conditioned, all |·| < 2)."""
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


def _horner2(coeffs: Sequence[float]) -> str:
    """P(z) = E(w) + z·O(w), w = z², E and O by Horner in w: two independent chains of half the
    length (the vectorised loop is bound by the latency of one chain, not by the count of flops;
    measured: about 1.35× faster than one chain, and four chains are no faster than two)."""
    even, odd = list(coeffs[0::2]), list(coeffs[1::2])
    return f"({_horner(even, 'w')}) + z * ({_horner(odd, 'w')})" if odd else _horner(even, "w")


def _outer_value(name: str, coeffs: Sequence[float], array: bool) -> str:
    """F = min(P(z), 1) (F ≤ 1 through the last rounding) or M = P(z)·u, u = 1/k (0 at k = inf)."""
    P = _horner2(coeffs)
    if name == "force":
        return f"np.minimum({P}, 1.0)" if array else f"min({P}, 1.0)"
    return f"({P}) * u"


# y = sqrt((k − 1)(k + 1))·(1/k): k − 1 is exact near k = 1, so y has full relative accuracy there;
# k is clipped at K_CLIP against overflow of (k − 1)(k + 1), and beyond it y = 1 in float64
K_CLIP = 1e150
_Z_LOOP = ["        xc = min(max(x, 1.0), 1e150)", "        u = 1.0 / x",
           "        y = np.sqrt((xc - 1.0) * (xc + 1.0)) * u if x <= 1e150 else 1.0",
           f"        z = y - {float(CENTRE)!r}", "        w = z * z"]
_Z_ARRAY = ["    kc = np.minimum(np.maximum(k, 1.0), 1e150)", "    u = 1.0 / np.maximum(k, 1.0)",
            "    y = np.where(k <= 1e150, np.sqrt((kc - 1.0) * (kc + 1.0)) * u, 1.0)",
            f"    z = y - {float(CENTRE)!r}", "    w = z * z"]


def _loop_head(fname: str, outs: str) -> list[str]:
    return ["", "", "@jit_contract", f"def {fname}_loop(k, {outs}):  # pragma: no cover - compiled",
            "    bad = 0", "    for i in range(k.size):", "        x = k[i]",
            "        if not x >= 0.0:", "            bad += 1", "        xi = min(x, 1.0)"]


def _kernel(fname: str, name: str, coeffs: Sequence[float]) -> list[str]:
    """Loop (numba) and array twin of one split law, branch-free (both branches computed, one
    selected, so that the loop vectorises): k ≤ 1 the exact polynomial, k > 1 F = P(z) or
    M = P(z)/k with z = y − CENTRE (``coeffs`` in powers of z)."""
    v_s, in_s = _inner_code(name, "xi", array=False)
    v_a, in_a = _inner_code(name, "ki", array=True)
    return [*_loop_head(fname, "out"), f"        {v_s}", f"        inner = {in_s}", *_Z_LOOP,
            f"        out[i] = inner if x <= 1.0 else {_outer_value(name, coeffs, False)}",
            "    return bad", "", "",
            f"def {fname}_array(k):", "    ki = np.minimum(k, 1.0)", f"    {v_a}", f"    inner = {in_a}", *_Z_ARRAY,
            f"    return np.where(k <= 1.0, inner, {_outer_value(name, coeffs, True)})"]


def _pair_kernel(fname: str, cf: Sequence[float], cm: Sequence[float]) -> list[str]:
    """F and M of two split laws in one pass: y (one sqrt, one division) computed once."""
    lines = _loop_head(fname, "out_f, out_m")
    arr = [f"def {fname}_array(k):", "    ki = np.minimum(k, 1.0)"]
    for name, tag in (("force", "f"), ("moment", "m")):
        v_s, in_s = _inner_code(name, "xi", array=False)
        v_a, in_a = _inner_code(name, "ki", array=True)
        lines += [f"        {v_s}", f"        inner_{tag} = {in_s}"]
        arr += [f"    {v_a}", f"    inner_{tag} = {in_a}"]
    lines += _Z_LOOP
    arr += _Z_ARRAY
    for name, tag, c in (("force", "f", cf), ("moment", "m", cm)):
        lines.append(f"        out_{tag}[i] = inner_{tag} if x <= 1.0 else {_outer_value(name, c, False)}")
    arr.append(f"    return (np.where(k <= 1.0, inner_f, {_outer_value('force', cf, True)}), "
               f"np.where(k <= 1.0, inner_m, {_outer_value('moment', cm, True)}))")
    return lines + ["    return bad", "", ""] + arr


def pairs(rows: Sequence[tuple]) -> list[tuple[int, int]]:
    """(force degree, moment degree) that ``numeric.law(tol)`` can pick together: for each tol at
    which a split law starts to qualify, the least degree of each quantity that qualifies (the
    cost grows with the degree), counting the float64 error as law(tol) does."""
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
    coefficients of P as literals) and its certified error (consumer:
    :mod:`contensou_sym.numeric.laws`)."""
    head = ['"""Generated from contensou_sym.generate._split_ladder_data by contensou_sym.generate.split_laws.numeric_source(); do not edit.',
            "",
            "LAWS rows: (key, name, quantity, degree, coefficients of P in z = y - centre, max_rel, k_at_max,",
            "centre, proved); the kernel of a law is <key with ':' -> '_'>_loop / _array: k <= 1 the exact",
            "polynomial, k > 1 F = P(y), M = P(y)/k with y = sqrt((k - 1)(k + 1))/k.  max_rel is the upper end",
            "of the ball-arithmetic enclosure of the law's max relative error (PROVED), rounded up; k_at_max",
            "the measured argmax; proved: max_rel is a proved bound.",
            "PAIRS: (force degree, moment degree) with a kernel friction_split_<df>_<dm>_loop(k, out_f, out_m)",
            "/ _array(k) -> (F, M) computing y once.",
            '"""', "", "import numpy as np", "", "from ._kernels import jit_contract", "", "LAWS = ("]
    body = []
    rows = []
    coeffs_of = {}
    for name in QUANTITY_NAMES:
        for law in split_ladder(name):
            key = f"{name}:split:{law.degree}"
            _val, ys = _split_ladder_data.SPLIT[f"{name}:{law.degree}"][1]
            proved = getattr(_split_ladder_data, "PROVED", {}).get(f"{name}:{law.degree}")
            if proved is None:
                raise DerivationError(f"{key}: no proved bound (run python -m contensou_sym.proofs.ladders)")
            coeffs = tuple(float(c) for c in centred_coeffs(law))
            with mpmath.workdps(30):
                y = mpmath.mpf(ys)
                kmax = float(1 / mpmath.sqrt((1 - y) * (1 + y)))
            row = (key, law.name, name, law.degree, coeffs, float_up(Fraction(proved[1])), kmax, float(CENTRE), True)
            rows.append(row)
            coeffs_of[name, law.degree] = coeffs
            head.append(f"    {row!r},")
            body += _kernel(key.replace(":", "_"), name, coeffs)
    head.append(")")
    both = pairs(rows)
    head += ["", f"PAIRS = {tuple(both)!r}"]
    for df, dm in both:
        body += _pair_kernel(f"friction_split_{df}_{dm}", coeffs_of["force", df], coeffs_of["moment", dm])
    return "\n".join(head + body) + "\n"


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
