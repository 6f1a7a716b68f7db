"""``formulas.tex``: every derived formula of the errata as LaTeX, for authors who cite it.

SymPy's LaTeX printer with the paper's notation (θ* for ``theta_star``, κ² for ``kappa2``, ε, …);
one ``equation`` environment per formula, labelled ``zh:`` + its equation (e.g. ``zh:1.3-k-le-1``)
and preceded by a comment with the equation as the paper numbers it and the computed status, so
that a paper can ``\\ref`` the verified form; then the proved bounds of the fits (1.4), (1.6)
(:mod:`contensou_sym.proofs`), their ends rounded outward.  The file is written beside the site by
``contensou-sym report``; nothing here compiles it.
"""

from __future__ import annotations

import re
from decimal import ROUND_CEILING, ROUND_FLOOR, Context, Decimal
from fractions import Fraction
from typing import Iterable

import sympy as sp

__all__ = ["to_latex", "label", "formulas_tex", "outward", "proved_bounds"]


def _names() -> dict:
    from ..derive import symbols as s

    return {s.theta_star: r"\theta^{*}", s.kappa2: r"\kappa^{2}", s.m_param: "m", s.mu2: r"\mu^{2}",
            s.x_horner: "x", s.eps: r"\varepsilon"}


def to_latex(obj) -> str:
    r"""LaTeX of a derived value: an expression, a matrix, a tuple, a mapping, or text.

    >>> from contensou_sym.derive.symbols import k, theta_star
    >>> to_latex(k * sp.sqrt(theta_star))
    'k \\sqrt{\\theta^{*}}'
    >>> to_latex((k, "a_b"))
    '\\left(k, \\text{a\\_b}\\right)'
    """
    if isinstance(obj, str):
        return r"\text{" + re.sub(r"([&%$#_{}])", r"\\\1", obj) + "}"
    if isinstance(obj, dict):
        return r",\quad ".join(f"{to_latex(k)}: {to_latex(v)}" for k, v in obj.items())
    if isinstance(obj, (list, tuple)):
        return r"\left(" + ", ".join(to_latex(x) for x in obj) + r"\right)"
    return sp.latex(sp.sympify(obj), symbol_names=_names())


def label(equation: str) -> str:
    """The LaTeX label of an equation of the paper: ``(1.3) k <= 1`` → ``zh:1.3-k-le-1``.

    >>> label("(1.3) k <= 1"), label("(2.4) theta*")
    ('zh:1.3-k-le-1', 'zh:2.4-theta-star')
    """
    text = equation.replace("<=", " le ").replace(">=", " ge ").replace("<", " lt ").replace(">", " gt ")
    text = text.replace("=", " eq ").replace("*", " star ").replace("'", " prime ")
    return "zh:" + "-".join(w for w in re.split(r"[^A-Za-z0-9.]+", text) if w).strip(".")


def outward(lo: Fraction, hi: Fraction, digits: int = 14) -> tuple[str, str]:
    """``lo`` rounded down and ``hi`` rounded up to ``digits`` significant digits (decimal text), so
    that the printed interval still holds the proved one.

    >>> outward(Fraction(1, 3), Fraction(2, 3), 4)
    ('0.3333', '0.6667')
    """
    def rounded(x: Fraction, mode: str) -> str:
        ctx = Context(prec=digits, rounding=mode)
        return str(ctx.divide(Decimal(x.numerator), Decimal(x.denominator)))

    return rounded(lo, ROUND_FLOOR), rounded(hi, ROUND_CEILING)


_FIT = {"force": (r"F_{(1.4)}", "F"), "moment": (r"M_{(1.6)}", "M")}


def proved_bounds() -> list[tuple[str, str, str]]:
    """(equation, label, LaTeX) of the proved enclosures of max |e| of the fits (1.4), (1.6): e the
    relative error fit/exact − 1 or the absolute error fit − exact, over k ∈ [0, ∞].

    Four proofs: a minute when the derivation store does not hold them yet.

    >>> eq, name, tex = proved_bounds()[0]        # doctest: +SKIP
    >>> eq, name, tex[:16]                        # doctest: +SKIP
    ('(1.4)', 'zh:1.4-max-rel-error', '0.39140025393443')
    """
    from ..proofs import fits

    out = []
    for quantity, equation in fits.FITS.items():
        fit, exact = _FIT[quantity]
        for kind, error in (("rel", rf"\frac{{{fit}(k)}}{{{exact}(k)}} - 1"), ("abs", rf"{fit}(k) - {exact}(k)")):
            enc = fits.fit_max_error(quantity, kind)
            lo, hi = outward(enc.lo, enc.hi)
            out.append((equation, f"{label(equation)}-max-{kind}-error",
                        rf"{lo} \le \max_{{k \ge 0}} \left| {error} \right| \le {hi}"))
    return out


def formulas_tex(errata: Iterable, source: str, bounds: Iterable[tuple[str, str, str]] = ()) -> str:
    """The text of ``formulas.tex`` for the ``errata`` (Verdicts with ``derived``) and the proved
    ``bounds`` (:func:`proved_bounds`).

    >>> from contensou_sym.derive.symbols import k
    >>> from contensou_sym.verification.verdicts import Verdict
    >>> e = Verdict("(1.3) k <= 1", "(1.3) k <= 1", "confirmed", derived=3 * sp.pi * k * (4 - k**2) / 32)
    >>> print(formulas_tex([e], "abc").split("\\n\\n", 1)[1])
    % (1.3) k <= 1: confirmed
    \\begin{equation}
      \\frac{3 \\pi k \\left(4 - k^{2}\\right)}{32}
      \\label{zh:1.3-k-le-1}
    \\end{equation}
    <BLANKLINE>
    """
    out = ["% formulas.tex -- every derived formula of the paper (Zhuravlev 1999) as LaTeX, written by",
           f"% `contensou-sym report` (source {source}). Each formula is derived with SymPy and compared",
           "% with the printed one; the comment before it gives the equation and the computed status.",
           "% Needs amsmath. Labels: zh:<equation>.", ""]
    seen: dict[str, int] = {}
    for e in errata:
        if e.derived is None:
            continue
        name = label(e.equation)
        seen[name] = seen.get(name, 0) + 1
        if seen[name] > 1:
            name += f"-{seen[name]}"
        out += [f"% {e.equation}: {e.status}", r"\begin{equation}", f"  {to_latex(e.derived)}",
                rf"  \label{{{name}}}", r"\end{equation}", ""]
    if bounds:
        out += ["% The maximum errors of the fits over k in [0, oo], proved by ball arithmetic (Arb; the ends",
                "% rounded outward to 14 digits).", ""]
    for equation, name, tex in bounds:
        out += [f"% {equation} max error: proved", r"\begin{equation}", f"  {tex}", rf"  \label{{{name}}}",
                r"\end{equation}", ""]
    return "\n".join(out)
