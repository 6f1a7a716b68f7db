"""The paper's formulas as printed (Zhuravlev 1999, OCR copy), and the errata.

Everything in this module is *transcribed*, never used as an answer: the derivations of
:mod:`contact`, :mod:`pade`, :mod:`sphere`, … produce the results, and :func:`errata` compares
them with what is printed here.  Where the OCR copy is garbled the transcription is a
reconstruction and says so.

Each record of :func:`errata` is a :class:`~contensou_sym.verdicts.Verdict` (subject = equation,
``detail`` = the note) whose ``status`` is:

* ``"confirmed"``      ``simplify(printed − derived) == 0``;
* ``"corrected"``      the printed formula differs from the derived one; the note says how;
* ``"reconstructed"``  the OCR text cannot be read as a formula; the note gives the reading.
"""

from __future__ import annotations

from typing import Callable

import sympy as sp

from ..base import args as _args
from ..derive import analysis
from ..derive import symbols as _s
from ..derive.calculus import is_zero
from ..derive.symbols import k
from ..base.store import stored
from .verdicts import Verdict, note, plain

ERRATA_STATUSES = ("confirmed", "corrected", "reconstructed")


def erratum(equation: str, status: str, printed, derived, note) -> Verdict:
    """The verdict on the printed formula ``equation``: ``printed`` against ``derived``, with the
    ``note`` (text, or the parts of :func:`.verdicts.note`).

    >>> erratum("(2.2)", "corrected", "u", "v", "typo: the slip speed is v").status
    'corrected'
    """
    parts = (note,) if isinstance(note, str) else tuple(note)
    return Verdict(equation, equation, status, plain(parts), printed, derived, note=parts if note else ())


def compare(equation: str, printed, derived, note_if_differs: str, note_if_same: str = "") -> Verdict:
    """Confirmed iff ``simplify(printed - derived) == 0``; otherwise corrected with the note.

    >>> compare("(1.4)", k / (1 + k), 1 - 1 / (1 + k), "differs").status
    'confirmed'
    >>> v = compare("(1.4)", k / (1 + k), 1 / (1 + k), "the printed fit differs")
    >>> v.status, v.detail
    ('corrected', 'the printed fit differs')
    """
    same = is_zero(sp.sympify(printed) - sp.sympify(derived))
    if same:
        return erratum(equation, "confirmed", printed, derived, note_if_same)
    return erratum(equation, "corrected", printed, derived, note_if_differs)


_SECTIONS: dict[str, Callable[[], list[Verdict]]] = {}


def section(func: Callable[[], list[Verdict]]) -> Callable[[], list[Verdict]]:
    """Register a function returning the errata of one part of the paper.

    The part is named by the function's name without its leading underscore (``_section1`` →
    ``"section1"``); each part is computed once, when first asked for (:func:`_part`).

    >>> from unittest import mock
    >>> with mock.patch.dict("contensou_sym.verification.paper._SECTIONS"):   # (the registry restored after)
    ...     @section
    ...     def _demo():
    ...         return [compare("demo", 1, 1, "differs")]
    ...     [e.status for e in errata("demo")]
    ['confirmed']
    """
    _SECTIONS[func.__name__.lstrip("_")] = func
    return func


@stored
def _part(name: str) -> tuple[Verdict, ...]:
    """The errata of the part ``name``, kept in the derivation store."""
    return tuple(_SECTIONS[name]())


def parts() -> list[str]:
    """Names of the registered parts, in the order of the paper.

    >>> parts()
    ['section1', 'section1_claims', 'section1_pade', 'section2', 'small_mu']
    """
    return list(_SECTIONS)


def errata(*names: str) -> list[Verdict]:
    """One record per printed formula: equation, status, printed, derived, note.

    With ``names``, only those parts (see :func:`parts`), so that a check of section 1 does not
    pay for the derivations of section 2.

    >>> [(e.equation, e.status) for e in errata("section1_claims")][:4]
    [('(1.3) F is continuous at k = 1', 'confirmed'), ("(1.3) F' is continuous at k = 1", 'confirmed'), ('(1.5) M is continuous at k = 1', 'confirmed'), ('(1.3) F = (3/8)πk + O(k²)', 'corrected')]
    >>> errata("section3")
    Traceback (most recent call last):
        ...
    ValueError: names must be one of 'section1', 'section1_claims', 'section1_pade', 'section2', 'small_mu', got 'section3'
    """
    for name in names:
        _args.choice("names", name, _SECTIONS)
    return [e for name in _SECTIONS if not names or name in names for e in _part(name)]


# =================================================================== section 1 ====================
# Symbols of the printed formulas are the package's own (one symbol table); θ* is asin(1/k).

def _theta_star():
    return sp.asin(1 / _s.k)


def printed_hertz_pressure() -> sp.Expr:
    """Section 1: σ = 3N/(2πε²) · sqrt(1 − ρ²/ε²).

    >>> printed_hertz_pressure()
    3*N*sqrt(1 - rho**2/epsilon**2)/(2*pi*epsilon**2)
    """
    return 3 * _s.N / (2 * sp.pi * _s.eps**2) * sp.sqrt(1 - _s.rho**2 / _s.eps**2)


def printed_force_per_area() -> sp.Expr:
    """(1.1): F_f = f ∬ σ cos θ dx dy — the integrand f σ cos θ, σ at the point (θ, q).

    >>> printed_force_per_area()
    3*N*f*sqrt(-k**2 + 2*k*q*cos(theta) - q**2 + 1)*cos(theta)/(2*pi*epsilon**2)
    """
    sigma = printed_hertz_pressure().subs(_s.rho, _s.eps * sp.sqrt(_s.q**2 + _s.k**2 - 2 * _s.q * _s.k * sp.cos(_s.theta)))
    return _s.f * sigma * sp.cos(_s.theta)


def printed_radicand() -> sp.Expr:
    """(1.2): the radicand of Q_n, −q² + 2qk cos θ + 1 − k².

    >>> printed_radicand()
    -k**2 + 2*k*q*cos(theta) - q**2 + 1
    """
    return -_s.q**2 + 2 * _s.q * _s.k * sp.cos(_s.theta) + 1 - _s.k**2


def printed_chord_ends() -> tuple[sp.Expr, sp.Expr]:
    """(1.2): q± = k cos θ ± sqrt(1 − k² sin²θ).

    >>> printed_chord_ends()[1]
    k*cos(theta) + sqrt(-k**2*sin(theta)**2 + 1)
    """
    r = sp.sqrt(1 - _s.k**2 * sp.sin(_s.theta) ** 2)
    return _s.k * sp.cos(_s.theta) - r, _s.k * sp.cos(_s.theta) + r


def printed_force_theta_integrand() -> dict[str, sp.Expr]:
    """(1.2) and the formula after it: F/(Nf) = (3/π)∫_0^{θ*} Q_1 dθ (k > 1), (3/2π)∫_0^π Q_1 dθ (k ≤ 1).

    Returned as the θ-integrand over θ ∈ [0, π] (k ≤ 1) and over θ ∈ [0, θ*] (k > 1); Q_1 is
    the package's derived Q_1 — the printed integrands have no cos θ.

    >>> printed_force_theta_integrand()["k<=1"]          # (3/2π) Q_1: no cos θ
    -3*k*(k*sin(theta) - 1)*(k*sin(theta) + 1)*cos(theta)/4
    """
    from ..derive import contact

    return {"k<=1": 3 / (2 * sp.pi) * contact.Q(1), "k>1": 3 / sp.pi * contact.Q(1)}


def printed_force() -> tuple[sp.Expr, sp.Expr]:
    """(1.3): F/(Nf) = (3/32)πk(4 − k²) for k ≤ 1; (3/64k)[4k²(4 − k²)θ* + 4(k² + 2)sqrt(k² − 1)] for k > 1.

    >>> printed_force()[0]
    3*pi*k*(4 - k**2)/32
    """
    k = _s.k
    return (sp.Rational(3, 32) * sp.pi * k * (4 - k**2),
            sp.Rational(3, 64) / k * (4 * k**2 * (4 - k**2) * _theta_star() + 4 * (k**2 + 2) * sp.sqrt(k**2 - 1)))


def printed_force_small_k() -> tuple[sp.Expr, int]:
    """After (1.3): F_f = (3/8)πNfk + O(k²), as (main term of F/(Nf), exponent of the O-term).

    >>> printed_force_small_k()
    (3*pi*k/8, 2)
    """
    return 3 * sp.pi * _s.k / 8, 2


def printed_force_large_k() -> tuple[sp.Expr, int]:
    """After (1.3): F_f = Nf(1 − 1/(10k²)) + O(1/k³), as (main term of F/(Nf), exponent −3).

    >>> printed_force_large_k()
    (1 - 1/(10*k**2), -3)
    """
    return 1 - 1 / (10 * _s.k**2), -3


def printed_moment_at_zero() -> sp.Expr:
    """Before (1.6): the Padé form "preserves the value at zero" of M/(Nfε), 3π/16 (its k = 0 value).

    >>> printed_moment_at_zero()
    3*pi/16
    """
    return 3 * sp.pi / 16


def printed_moment_large_k() -> sp.Expr:
    """Before (1.6): "… and the behaviour at infinity": M/(Nfε) ~ 1/(5k) (the fit's leading term).

    >>> printed_moment_large_k()
    1/(5*k)
    """
    return 1 / (5 * _s.k)


def printed_moment_about_ic_theta_integrand() -> dict[str, sp.Expr]:
    """M_h/(Nfε) = (3/2π) × {∫_0^π Q_2 dθ, k ≤ 1;  2∫_0^{θ*} Q_2 dθ, k > 1} (reconstructed).

    The OCR text reads "2π ∫_0^0 Q_2(θ,k)dθ, k ≤ 1 / 2θ_0^* Q_2(q,k)dθ, 2 > 1"; the reading
    here is the one consistent with Q_2 taken over the whole chord [q−, q+].

    >>> sp.simplify(printed_moment_about_ic_theta_integrand()["k>1"] / printed_moment_about_ic_theta_integrand()["k<=1"])
    2
    """
    from ..derive import contact

    return {"k<=1": 3 / (2 * sp.pi) * contact.Q(2), "k>1": 2 * 3 / (2 * sp.pi) * contact.Q(2)}


def printed_moment() -> tuple[sp.Expr, sp.Expr]:
    """(1.5), printed as "M_f°": (3/128) × {π(8 − 8k² + 3k⁴); 2[(8 − 8k² + 3k⁴)θ* + 3(2 − k²)sqrt(k² − 1)]}.

    The printed k > 1 line lacks the closing bracket; it is closed at the end of the line.

    >>> printed_moment()[0]
    3*pi*(3*k**4 - 8*k**2 + 8)/128
    """
    k = _s.k
    c = 8 - 8 * k**2 + 3 * k**4
    return (sp.Rational(3, 128) * sp.pi * c,
            sp.Rational(3, 128) * 2 * (c * _theta_star() + 3 * (2 - k**2) * sp.sqrt(k**2 - 1)))


def _branchwise(equation: str, printed: tuple, derived: tuple, note_if_differs: str,
                note_if_same: str = "") -> list[Verdict]:
    labels = ("k <= 1", "k > 1")
    return [compare(f"{equation} {lab}", p, d, note_if_differs, note_if_same)
            for lab, p, d in zip(labels, printed, derived)]


@section
def _section1() -> list[Verdict]:
    from ..derive import contact

    out = [compare("sigma (section 1)", printed_hertz_pressure(), contact.hertz_pressure(),
                   "printed Hertz pressure differs from the model",
                   "the model's input; normalised: the integral of σ over the disk is N"),
           compare("(1.1)", printed_force_per_area(), contact.force_per_area(),
                   "printed integrand of (1.1) differs from Coulomb's elementary force",
                   "$f*sigma*cos(theta)$: the projection of the Coulomb element on the slip of C"),
           compare("(1.2) radicand", printed_radicand(), contact.radicand(),
                   "printed radicand differs from $1 - rho**2/eps**2$ in (θ, q)"),
           compare("(1.2) q_pm", sp.Matrix(printed_chord_ends()), sp.Matrix(contact.chord_ends()),
                   "printed chord ends differ"),
           compare("(1.2) sin theta*", 1 / _s.k, sp.sin(contact.theta_star()),
                   "printed sin θ* differs", "$sin(theta_star) = eps/h = eps*omega/v = 1/k$")]
    pf = printed_force_theta_integrand()
    out.append(compare("(1.2) F integrand k > 1", pf["k>1"], 2 * contact.force_density(),
                       "the printed integrand $(3*N*f/pi)*Q_1$ lacks the factor cos θ: the element's "
                       "force projects on the slip of C with cos θ; $F/(N*f) = (3/pi)*Integral(cos(theta)*Q_1, "
                       "(theta, 0, theta_star))$. (1.3) is right, so the omission is in the print only"))
    out.append(compare("(1.2') F integrand k <= 1", pf["k<=1"], contact.force_density(),
                       "the printed integrand $(3*N*f/(2*pi))*Q_1$ lacks the factor cos θ; "
                       "$F/(N*f) = (3/(2*pi))*Integral(cos(theta)*Q_1, (theta, 0, pi))$"))
    out += _branchwise("(1.3)", printed_force(), contact.branches("force"),
                       "printed (1.3) differs from the derived force")
    pm = printed_moment_about_ic_theta_integrand()
    for lab, key, dens in (("k <= 1", "k<=1", contact.moment_about_ic_density()),
                           ("k > 1", "k>1", 2 * contact.moment_about_ic_density())):
        e = compare(f"M_h integrals {lab}", pm[key], dens, "reconstructed M_h integrand differs")
        out.append(erratum(e.equation, "reconstructed" if e.status == "confirmed" else "corrected",
                           e.printed, e.derived,
                           "OCR garbled (“2π ∫₀⁰ Q₂ dθ … 2θ₀* Q₂(q,k) dθ, 2 > 1”); read as "
                           "$M_h/(N*f*eps) = (3/(2*pi))*Piecewise((Integral(Q_2, (theta, 0, pi)), k <= 1), "
                           "(2*Integral(Q_2, (theta, 0, theta_star)), True))$, "
                           "which the derivation confirms" + ("" if e.status == "confirmed" else "; DIFFERS")))
    M_in, M_out = contact.branches("moment")
    Mh_in, Mh_out = contact.branches("moment_about_ic")
    F_in, F_out = contact.branches("force")
    out.append(compare("M_f = M_f^h - h F_f", sp.Matrix([Mh_in - _s.k * F_in, Mh_out - _s.k * F_out]),
                       sp.Matrix([M_in, M_out]), "the transfer of the moment from I to C fails",
                       "moment about C = moment about I − hF ($h = k*eps$), both branches"))
    out += _branchwise("(1.5)", printed_moment(), (M_in, M_out),
                       "printed (1.5) differs from the derived moment about the contact centre",
                       "(1.5) is M_f, the moment about the contact CENTRE (not M_f^h about the "
                       "instantaneous centre, which is larger by k F); the k > 1 line lacks its "
                       "closing bracket in the print")
    return out


# ----------------------------------------------------- section 1: the claims on F and M -------
# Continuity and C¹ at k = 1 ((1.3), (1.5)) and the expansions printed after (1.3) and kept by
# (1.6), judged against the one-sided limits and series of :mod:`contensou_sym.analysis`.

_LETTER = {"force": "F", "moment": "M", "moment_about_ic": "M_h"}


def singularity_note(quantity: str) -> tuple:
    """Which derivative is first discontinuous at k = 1 and why, from the leading term of
    outer − inner (:func:`.analysis.leading_singular_term`), as the parts of a note.

    >>> print(plain(singularity_note("force")))
    F: outer − inner = 4*sqrt(2)*(k - 1)**(5/2)/5 + …, a half-integer power: its derivatives of order 0 to 2 vanish at k = 1+, the one of order 3 behaves like 1/sqrt(k - 1) and tends to oo; no derivative has a finite non-zero jump.
    """
    name = _LETTER[quantity]
    term = analysis.leading_singular_term(quantity)
    if term == 0:
        return note(f"{name}: both branches are one analytic function; C^∞ at k = 1")
    n = analysis.smoothness_class(quantity) + 1
    m = sp.Poly(sp.expand(term.subs(k, 1 + sp.Symbol("x", positive=True) ** 2)), sp.Symbol("x", positive=True))
    power = sp.Rational(m.degree(), 2)
    if power.q == 2:
        return note(f"{name}: outer − inner = ", term, f" + …, a half-integer power: its derivatives of order 0 to "
                    f"{n - 1} vanish at k = 1+, the one of order {n} behaves like ", (k - 1) ** sp.Rational(-1, 2),
                    " and tends to ", analysis.jump(quantity, n), "; no derivative has a finite non-zero jump.")
    return note(f"{name}: outer − inner = ", term, f" + …, an integer power: the derivative of order {n} jumps by ",
                analysis.jump(quantity, n))


def _claim_continuous(quantity: str, equation: str, said: str) -> Verdict:
    left, _ = analysis.one_sided_limits(quantity, 0)
    ok = analysis.jump(quantity, 0) == 0
    name = _LETTER[quantity]
    parts = note(f"{name}(1−) = ", left, f" = {name}(1+); sharp class C{_sup(analysis.smoothness_class(quantity))}. ",
                 *singularity_note(quantity))
    return claim_verdict(said, equation, "confirmed" if ok else "corrected",
                         parts if ok else note("jump ", analysis.jump(quantity, 0), "; ", *parts),
                         sp.Eq(sp.Function(name)(1), left))


def claim_verdict(subject: str, equation: str, status: str, parts: tuple, derived) -> Verdict:
    """A claim of section 1 judged: ``parts`` the evidence (a note), ``derived`` what holds.

    >>> v = claim_verdict("F(0) = 0", "(1.3)", "confirmed", note("F(0) = ", sp.Integer(0)), sp.Integer(0))
    >>> v.detail, v.note
    ('F(0) = 0', ('F(0) = ', 0))
    """
    return Verdict(subject, equation, status, plain(parts), subject, derived, note=parts)


def _sup(n) -> str:
    return str(n).translate(_SUPERSCRIPT) if set(str(n)) <= set("0123456789-()") else f"^{n}"


def claim_force_continuous() -> Verdict:
    """(1.3): F is continuous at k = 1.

    >>> claim_force_continuous().status
    'confirmed'
    """
    return _claim_continuous("force", "(1.3)", "F is continuous at k = 1")


def claim_force_derivative_continuous() -> Verdict:
    """(1.3): "both the first derivative of F and F itself are continuous" at k = 1.

    >>> v = claim_force_derivative_continuous()
    >>> v.status, v.detail
    ('confirmed', 'F′(1−) = 3*pi/32, F′(1+) = 3*pi/32; holds, and more: F is C² (F″ continuous too, F″(1) = -9*pi/16), F⁽³⁾(1+) = oo')
    """
    left, right = analysis.one_sided_limits("force", 1)
    ok = left == right
    n = analysis.smoothness_class("force")
    parts = note("F′(1−) = ", left, ", F′(1+) = ", right, f"; holds, and more: F is C{_sup(n)} (F″ continuous too, "
                 "F″(1) = ", analysis.one_sided_limits('force', 2)[0], f"), F{_sup(f'({n + 1})')}(1+) = ",
                 analysis.jump('force', n + 1))
    return claim_verdict("F' is continuous at k = 1", "(1.3)", "confirmed" if ok else "corrected", parts,
                         sp.Eq(sp.Derivative(sp.Function("F")(k), k).subs(k, 1), left))


def claim_moment_continuous() -> Verdict:
    """(1.5): "Like the function (1.3) it is continuous at the point k = 1".

    >>> claim_moment_continuous().detail[:44]
    'M(1−) = 9*pi/128 = M(1+); sharp class C². M:'
    """
    return _claim_continuous("moment", "(1.5)", "M is continuous at k = 1")


_SUPERSCRIPT = str.maketrans("0123456789-()", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁽⁾")


def _order_text(exponent: int) -> str:
    """k^e as printed in the claims: k, k³, 1/k⁴, 1."""
    if exponent == 0:
        return "1"
    if exponent > 0:
        return "k" + ("" if exponent == 1 else str(exponent).translate(_SUPERSCRIPT))
    return "1/k" + ("" if exponent == -1 else str(-exponent).translate(_SUPERSCRIPT))


def _derived_terms(quantity: str, at: str, beyond: int) -> list[tuple[int, sp.Expr]]:
    """[(exponent of k, coefficient)] of the derived expansion at k = 0 (ascending) or k = ∞
    (descending), complete up to and including the first term past the exponent ``beyond``;
    at k = 0 the series is the k ≤ 1 polynomial itself (it terminates)."""
    if at == "0":
        return sorted(((i, c) for (i,), c in analysis.inner_polynomial(quantity).terms()), key=lambda t: t[0])
    n = 2
    while True:
        terms = analysis.terms_at_infinity(quantity, n)
        if terms[-1][0] < beyond:
            return terms
        n += 2


def expansion_verdict(quantity: str, at: str, main: sp.Expr, order: int) -> tuple[str, str]:
    """Judge a printed "quantity = main + O(k^order)" as k → 0 (``at="0"``) or k → ∞ (``at="oo"``).

    The derived expansion is split at the printed order: its terms before it (exponents < order at
    0, > order at ∞) must add up to ``main``, and its first term after them is the true remainder.
    ``"confirmed"`` iff ``main`` is right and the remainder is exactly of the printed order (a
    sharp O-term); ``"corrected"`` if ``main`` differs or the O-term is not the true order of the
    remainder (too weak, as when a printed O(k²) hides a remainder that is O(k³); or false).
    Returns (status, detail).

    >>> status, detail = expansion_verdict("force", "0", 3 * sp.pi * k / 8, 2)
    >>> status
    'corrected'
    >>> print(plain(detail))                           # detail: the parts of a note
    printed F = 3*pi*k/8 + O(k²); derived F = 3*pi*k/8 + -3*pi*k**3/32 exactly for 0 ≤ k ≤ 1: the remainder is -3*pi*k**3/32 = O(k³), not merely O(k²) (there is no k² term)
    >>> expansion_verdict("force", "0", 3 * sp.pi * k / 8, 3)[0]
    'confirmed'
    """
    _args.choice("at", at, ("0", "oo"))
    terms = _derived_terms(quantity, at, order)
    before = (lambda p: p < order) if at == "0" else (lambda p: p > order)
    lead = sp.Add(*[c * k**p for p, c in terms if before(p)])
    rest = [(p, c) for p, c in terms if not before(p)]
    main_ok = is_zero(sp.sympify(main) - lead)
    name = _LETTER[quantity]
    printed = note(f"printed {name} = ", main, f" + O({_order_text(order)}); derived ")
    if not rest:
        sharp = False
        detail = note(f"{name} = ", lead, " exactly: the remainder is 0")
    else:
        p1, c1 = rest[0]
        sharp = p1 == order
        more = len(rest) > 1 or at == "oo"
        exact = " exactly for 0 ≤ k ≤ 1" if at == "0" and not more else ""
        rem = c1 * k**p1
        detail = note(f"{name} = ", lead, " + ", rem, (" + …" if more else "") + exact + ": the remainder is ", rem,
                      (" + …" if more else "") + f" = O({_order_text(p1)})")
        if not sharp:
            missing = "there is no " + _order_text(order) + " term" if (p1 > order if at == "0" else p1 < order) \
                else "the remainder is larger than printed"
            detail += (f", not merely O({_order_text(order)}) ({missing})",)
    if not main_ok:
        detail = note(f"the terms before O({_order_text(order)}) are ", lead, ", not ", main, "; ", *detail)
    status = "confirmed" if main_ok and sharp else "corrected"
    return status, printed + detail


def _printed_claim(name: str):
    from ..verification import paper

    return getattr(paper, name)()


def claim_force_small_k() -> Verdict:
    """(1.3) remark: F = (3/8)πk + O(k²) as k → 0 (:func:`paper.printed_force_small_k`).

    >>> claim_force_small_k().status                   # the O(k²) is not sharp: the remainder is O(k³)
    'corrected'
    """
    main, order = _printed_claim("printed_force_small_k")
    status, detail = expansion_verdict("force", "0", main, order)
    return claim_verdict("F = (3/8)πk + O(k²)", "(1.3)", status, detail, analysis.series_at_zero("force", 6))


def claim_force_large_k() -> Verdict:
    """(1.3) remark: F = 1 − 1/(10k²) + O(1/k³) as k → ∞ (:func:`paper.printed_force_large_k`).

    >>> print(claim_force_large_k().detail)
    printed F = 1 - 1/(10*k**2) + O(1/k³); derived F = 1 - 1/(10*k**2) + -3/(280*k**4) + …: the remainder is -3/(280*k**4) + … = O(1/k⁴), not merely O(1/k³) (there is no 1/k³ term)
    """
    main, order = _printed_claim("printed_force_large_k")
    status, detail = expansion_verdict("force", "oo", main, order)
    return claim_verdict("F = 1 − 1/(10k²) + O(1/k³)", "(1.3)", status, detail,
                         analysis.series_at_infinity("force", 3) + sp.O(k**-6, (k, sp.oo)))


def claim_moment_at_zero() -> Verdict:
    """M(0) = 3π/16: the value at zero that the Padé form (1.6) preserves.

    >>> claim_moment_at_zero().detail
    'M(0) = 3*pi/16; M = 9*pi*k**4/128 - 3*pi*k**2/16 + 3*pi/16 exactly for 0 ≤ k ≤ 1'
    """
    m0 = analysis.inner_polynomial("moment").as_expr().subs(k, 0)
    said = _printed_claim("printed_moment_at_zero")
    ok = is_zero(m0 - said)
    detail = note("M(0) = ", m0, "; M = ", analysis.series_at_zero('moment', 3), " exactly for 0 ≤ k ≤ 1")
    return claim_verdict("M(0) = 3π/16", "(1.5)", "confirmed" if ok else "corrected",
                         detail if ok else note("printed ", said, "; ", *detail), sp.Eq(sp.Function("M")(0), m0))


def claim_moment_large_k() -> Verdict:
    """M ~ 1/(5k) as k → ∞: the behaviour at infinity that the Padé form (1.6) preserves.

    >>> claim_moment_large_k().detail
    'M = 1/(5*k) + 1/(70*k**3) + O(1/k⁵)'
    """
    one, two = analysis.series_at_infinity("moment", 1), analysis.series_at_infinity("moment", 2)
    said = _printed_claim("printed_moment_large_k")
    ok = is_zero(one - said)
    detail = note("M = ", one, " + ", two - one, " + O(1/k⁵)")
    return claim_verdict("M ~ 1/(5k) as k → ∞", "(1.5)", "confirmed" if ok else "corrected",
                         detail if ok else note("printed M ∼ ", said, "; ", *detail), two + sp.O(k**-5, (k, sp.oo)))


CLAIMS = (claim_force_continuous, claim_force_derivative_continuous, claim_moment_continuous,
          claim_force_small_k, claim_force_large_k, claim_moment_at_zero, claim_moment_large_k)


def paper_claims() -> list[Verdict]:
    """One record per claim of section 1 on F and M (continuity, C¹, the expansions at 0 and ∞).

    >>> [c.status for c in paper_claims()]
    ['confirmed', 'confirmed', 'confirmed', 'corrected', 'corrected', 'confirmed', 'confirmed']
    """
    return [c() for c in CLAIMS]



@section
def _section1_claims() -> list[Verdict]:
    """The statements of section 1 on continuity at k = 1 and on the behaviour for small and
    large k, as judged by :func:`paper_claims`."""
    return [erratum(f"{c.equation} {c.subject}", c.status, c.subject, c.derived, c.note)
            for c in paper_claims()]


# =================================================================== section 1, Padé verdicts ===

def printed_force_pade() -> tuple[sp.Expr, sp.Expr]:
    """(1.4): F_f = Nf·3πk/(8 + 3πk) = Nf·3πv/(8εω + 3πv).

    >>> printed_force_pade()[1]
    3*pi*N*f*v/(8*epsilon*omega + 3*pi*v)
    """
    k, v, e, w = _s.k, _s.v, _s.eps, _s.omega
    Nf = _s.N * _s.f
    return Nf * 3 * sp.pi * k / (8 + 3 * sp.pi * k), Nf * 3 * sp.pi * v / (8 * e * w + 3 * sp.pi * v)


def printed_moment_pade() -> tuple[sp.Expr, sp.Expr]:
    """(1.6): M_f = 3πNε/(16 + 15πk) = 3πNfε²ω/(16εω + 15πv) (the first form as printed, without f).

    >>> printed_moment_pade()[0]                        # as printed: without f
    3*pi*N*epsilon/(15*pi*k + 16)
    """
    k, v, e, w = _s.k, _s.v, _s.eps, _s.omega
    return (3 * sp.pi * _s.N * e / (16 + 15 * sp.pi * k),
            3 * sp.pi * _s.N * _s.f * e**2 * w / (16 * e * w + 15 * sp.pi * v))


def _fmt_err(rep) -> tuple:
    """A maximum error as note parts: the value (4 digits) at k (4 digits, or k → ∞)."""
    import mpmath

    from .verdicts import Number

    where = ("k → ∞",) if rep.k == mpmath.inf else ("k = ", Number(rep.k, 4))
    return (Number(rep.value, 4), " at ", *where)


@section
def _section1_pade() -> list[Verdict]:
    """(1.4), (1.6) against their derivation from the stated conditions, what they preserve,
    and the verdict on "approximates function (1.3) quantitatively fairly well"."""
    from ..derive import pade

    k, v, e, w = _s.k, _s.v, _s.eps, _s.omega
    Nf = _s.N * _s.f
    F4, M6 = pade.force_pade(), pade.moment_pade()
    in_v = {k: v / (e * w)}
    pf, pm = printed_force_pade(), printed_moment_pade()
    out = [compare("(1.4) in k", pf[0], Nf * F4, "printed (1.4) differs from the fit derived from F′(0), F(∞)",
                   "derived from $alpha*k/(1 + beta*k)$ with the slope $F'(0) = 3*pi/8$ and the limit F(∞) = 1"),
           compare("(1.4) in v, omega", pf[1], Nf * F4.subs(in_v), "printed (1.4) in v, omega differs",
                   "$k = v/(eps*omega)$"),
           compare("(1.6) in k", pm[0], Nf * e * M6,
                   "the printed first form $3*pi*N*eps/(16 + 15*pi*k)$ lacks the factor f: "
                   "$M_f = 3*pi*N*f*eps/(16 + 15*pi*k)$ (the second form, and (2.4), have it)"),
           compare("(1.6) in v, omega", pm[1], Nf * e * M6.subs(in_v), "printed (1.6) in v, omega differs",
                   "derived from $A/(1 + B*k)$ with $M(0) = 3*pi/16$ and $k*M -> 1/5$; $k = v/(eps*omega)$")]
    fits = printed_fits_in_k()
    for eq, fit, name, said in (("(1.4)", fits["force"], "force", ("slope at 0", "leading term at ∞")),
                                ("(1.6)", fits["moment"], "moment", ("value at 0", "leading term at ∞"))):
        props = pade.preserved_properties(fit, name)
        kept = [p for p, (_, _, ok) in props.items() if ok]
        lost: list = []
        for p, (x, a, ok) in props.items():
            if not ok:
                lost += [", " if lost else "", f"{p} (", a, " instead of ", x, ")"]
        status = "confirmed" if all(props[p][2] for p in said) else "corrected"
        out.append(erratum(f"{eq} preserves " + " and ".join(said), status, " and ".join(said),
                           fit, note("keeps " + ", ".join(kept) + "; does not keep ", *lost)))
    errs = printed_fit_errors()
    status = fairly_well_verdict({q: errs[q, "rel"].value for q in ("force", "moment")})
    parts = note("not “fairly well”: over k ∈ [0, ∞) (1.4) is off by up to ", *_fmt_err(errs['force', 'rel']),
                 " relative and ", *_fmt_err(errs['force', 'abs']), " absolute (in units of Nf), and (1.6) by up to ",
                 *_fmt_err(errs['moment', 'rel']), " relative and ", *_fmt_err(errs['moment', 'abs']),
                 " absolute (units Nfε): both underestimate the friction, by about 40 % and 50 % at their worst, "
                 "with the instantaneous centre inside the contact (k < 1). The qualitative shape (F increasing "
                 "from 0 to 1, M decreasing from 3π/16 to 0) is right; contensou_sym.rational gives laws of the "
                 "same kind good to 10⁻² … 10⁻⁴")
    if status == "confirmed":
        parts = note("both fits are within ", FAIRLY_WELL, " relative of (1.3)/(1.5) over k ∈ [0, ∞): (1.4) ",
                     *_fmt_err(errs['force', 'rel']), ", (1.6) ", *_fmt_err(errs['moment', 'rel']))
    worst = sp.Tuple(*(sp.Float(_decimal(abs(errs[q, "rel"].value)), 4) for q in ("force", "moment")))
    out.append(erratum("(1.4), (1.6) 'approximates (1.3) quantitatively fairly well'", status,
                       "fairly well", worst, parts))
    return out


def _decimal(x) -> str:
    """An mpf as a decimal string (for a SymPy Float)."""
    import mpmath

    return mpmath.nstr(x, 15)


#: The reading of "approximates function (1.3) quantitatively fairly well": a relative error of at
#: most 10 % over k ∈ [0, ∞), for (1.4) and for (1.6) (an engineering approximation of a friction law,
#: whose coefficient f is itself seldom known better).  The verdict is this comparison.
FAIRLY_WELL = sp.Rational(1, 10)


def fairly_well_verdict(max_rel_errors: dict, tol=FAIRLY_WELL) -> str:
    """"confirmed" iff every max |relative error| is at most ``tol``, else "corrected".

    >>> fairly_well_verdict({"force": 0.05, "moment": 0.08}), fairly_well_verdict({"force": -0.39, "moment": -0.48})
    ('confirmed', 'corrected')
    """
    return "confirmed" if all(abs(sp.Float(str(e), 30)) <= tol for e in max_rel_errors.values()) else "corrected"


def printed_fits_in_k() -> dict[str, sp.Expr]:
    """(1.4) and (1.6) as printed in v, ω (the forms with f), divided by Nf and Nfε, with v = kεω.

    >>> printed_fits_in_k()
    {'force': 3*pi*k/(3*pi*k + 8), 'moment': 3*pi/(15*pi*k + 16)}
    """
    v, e, w = _s.v, _s.eps, _s.omega
    in_k = {v: _s.k * e * w}
    F = sp.simplify(printed_force_pade()[1].subs(in_k) / (_s.N * _s.f))
    M = sp.simplify(printed_moment_pade()[1].subs(in_k) / (_s.N * _s.f * e))
    return {"force": F, "moment": M}


def printed_fit_errors() -> dict:
    """Max abs and rel error over k ∈ [0, ∞) of the printed fits (:func:`printed_fits_in_k`) against
    (1.3)/(1.5); :func:`pade.paper_fit_errors` (cached) when they are the derived fits, as they are.

    >>> import mpmath
    >>> {key: mpmath.nstr(r.value, 6) for key, r in printed_fit_errors().items()}
    {('force', 'rel'): '-0.3914', ('force', 'abs'): '-0.343703', ('moment', 'rel'): '-0.478532', ('moment', 'abs'): '-0.230681'}
    """
    from ..derive import pade

    fits = printed_fits_in_k()
    derived = {"force": pade.force_pade(), "moment": pade.moment_pade()}
    if all(is_zero(fits[q] - derived[q]) for q in fits):
        return pade.paper_fit_errors()
    return {(q, kind): pade.error_report(fits[q], q, kind) for q in fits for kind in pade.ERROR_KINDS}


# =================================================================== section 2 ====================
# The printed formulas of section 2.  OCR readings: "ν" is v throughout (2.3), (2.6), the integral
# curves; "16 ε i ω_z |" in (2.4) is 16ε|ω_z|; "elliptic right-hand side" before (2.7) is read as
# "homogeneous (quadratic) right-hand side".  Symbols are the package's (u = Rω_z real, so |u|).

def printed_section2() -> dict[str, object]:
    """Section 2 as printed: (2.1)–(2.8), the first integrals, the quadratures, the integral curves.

    >>> printed_section2()["(2.8)"]
    (8*mu*u + 3*pi*v)*(16*mu*u + 15*pi*v)
    """
    R, m, N, f, e, mu = _s.R, _s.m, _s.N, _s.f, _s.eps, _s.mu
    v, u, al, wx, wy, wz = _s.v, _s.u, _s.alpha, _s.omega_x, _s.omega_y, _s.omega_z
    F = 3 * sp.pi * N * f * v / (8 * e * sp.Abs(wz) + 3 * sp.pi * v)
    Fx, Fy = -F * sp.cos(al), -F * sp.sin(al)
    Mz = 3 * sp.pi * N * f * e**2 * wz / (16 * e * sp.Abs(wz) + 15 * sp.pi * v)
    J = sp.Rational(2, 5) * m * R**2
    den = 8 * mu * sp.Abs(u) + 3 * sp.pi * v
    up, vv = _s.up, _s.v
    return {
        "(2.1)": sp.Matrix([_s.xdot - R * wy, _s.ydot + R * wx]),
        "(2.2)": u - sp.sqrt(_s.v_x**2 + _s.v_y**2),  # printed "u = sqrt(v_x² + v_y²)"
        "(2.3)": sp.Matrix([Fx, Fy]),
        "(2.4)": sp.Matrix([R * Fy, -R * Fx, Mz]),
        "(2.5)": sp.Matrix([R * Fy / J, -R * Fx / J, -Mz / J, Fx / m, Fy / m]),
        "(2.6)": sp.Matrix([-5 * v * sp.sin(al) / (R * den), 5 * v * sp.cos(al) / (R * den),
                            -5 * mu**2 * u / (16 * mu * sp.Abs(u) + 15 * sp.pi * v), -7 * v / den, 0]),
        "tau": 3 * sp.pi * N * f / (2 * m),
        "first integrals": sp.Matrix([al, wx, 7 * R * wy + 5 * v]),
        "omega_y": (_s.C_x - 5 * v) / (7 * R),
        "x": (2 * v + _s.C_x) / 7,             # the integrand of x = (1/7)∫(2v + const) dt
        "y": _s.y0 - R * wx * _s.time,
        "dv/du": 7 * v * (16 * mu * sp.Abs(u) + 15 * sp.pi * v) / (5 * mu**2 * u * den),
        "(2.7)": sp.Matrix([-5 * mu**2 * up * (8 * mu * up + 3 * sp.pi * vv),
                            -7 * vv * (16 * mu * up + 15 * sp.pi * vv)]),
        "(2.8)": (16 * mu * up + 15 * sp.pi * vv) * (8 * mu * up + 3 * sp.pi * vv),
        "v ~ beta^-1": sp.Integer(1),          # "all the other solutions u ~ 1/β, v ~ 1/β"
    }


@section
def _section2() -> list[Verdict]:
    """(2.1)–(2.8) and the claims of section 2 against :mod:`sphere` and :mod:`similarity`."""
    from ..derive import similarity, sphere

    P = printed_section2()
    rs = sphere.reduced_system()
    ne = sphere.newton_euler()
    qd = sphere.quadratures()
    fi = sphere.first_integrals()
    du, dv = similarity.planar_rates()
    h = similarity.homogeneous_system()
    tq = sphere.friction_torque()
    u, up = _s.u, _s.up
    ratio = sp.cancel(rs[_s.v] / rs[u])
    out = [
        compare("(2.1)", P["(2.1)"], sphere.contact_velocity(), "printed (2.1) differs",
                "velocity of the contact point, ṙ + ω × (−R e_z)"),
        compare("(2.2)", P["(2.2)"], _s.v - sp.sqrt(_s.v_x**2 + _s.v_y**2),
                "typo: the modulus of the slip velocity is printed as $u = sqrt(v_x**2 + v_y**2)$; it is "
                "v (u is Rω_z from (2.6) on, and cos α = v_x/v uses v)"),
        compare("(2.3)", P["(2.3)"], sphere.friction_force(), "printed (2.3) differs from (1.4) applied to the slip",
                "confirmed with ν read as v (OCR)"),
        compare("(2.4) M_x, M_y", P["(2.4)"][:2, 0], tq[:2, 0], "printed M_x, M_y differ",
                "moment of F applied at the contact point about the centre"),
        compare("(2.4) M_z", P["(2.4)"][2], -tq[2],
                "printed M_z differs from (1.6)",
                "with the OCR '16 ε i ω_z |' read as 16ε|ω_z|; note the sign convention: (2.4) "
                "calls M_z the moment acting on the body, but it points along ω_z — it is the "
                "resisting moment, acting as −M_z, which is how (2.5) uses it"),
        compare("(2.5)", P["(2.5)"], sp.Matrix([ne[k_] for k_ in (_s.omega_x, _s.omega_y, _s.omega_z, _s.xdot, _s.ydot)]),
                "printed (2.5) differs from Newton–Euler", "with J = 2/5 mR² derived by integration"),
        compare("tau", P["tau"], sphere.time_scale(), "printed time scale differs", "dτ/dt = 3πNf/(2m)"),
        compare("(2.6)", P["(2.6)"], sp.Matrix([rs[k_] for k_ in sphere.STATE]),
                "printed (2.6) differs from the change of variables of (2.5)",
                "all five equations, with ν read as v (OCR)"),
        compare("first integrals", sp.zeros(3, 1),
                sp.Matrix([fi["alpha"][1], fi["omega_x"][1], fi["7R omega_y + 5v"][1]]),
                "a printed first integral is not constant",
                "dα/dτ = 0; for α = 0 d(ω_x)/dτ = 0 and d(7Rω_y + 5v)/dτ = 0"),
        compare("quadrature omega_y", P["omega_y"], qd["omega_y"], "printed ω_y quadrature differs",
                "ω_y = (const − 5v)/(7R)"),
        compare("quadrature x", P["x"], qd["xdot"], "printed x quadrature differs",
                "x = x_0 + (1/7)∫(2v + const) dt is right (dimensional t; const = 7Rω_y + 5v)"),
        compare("quadrature y", P["y"], qd["y"], "printed y quadrature differs",
                "y = y_0 − Rω_x t is right: with α = 0 the slip is along x, v_y = ẏ + Rω_x = 0"),
        compare("integral curves dv/du", P["dv/du"], ratio, "printed dv/du differs", "with ν read as v (OCR)"),
        compare("(2.7)", P["(2.7)"], sp.Matrix([h["du/dbeta"], h["dv/dbeta"]]),
                "printed (2.7) differs",
                "dβ = dτ/((16μu + 15πv)(8μu + 3πv)); the right-hand side is homogeneous quadratic "
                "(the OCR's 'elliptic right-hand side')"),
        compare("(2.8)", P["(2.8)"], h["dtau/dbeta"], "printed (2.8) differs", "dτ/dβ"),
    ]
    rhs_status = right_hand_side_verdict([h["du/dbeta"], h["dv/dbeta"]], (up, _s.v))
    out.append(erratum(
        "(2.7) 'elliptic right-hand side'", rhs_status, "elliptic",
        "elliptic" if rhs_status == "confirmed" else "homogeneous" if rhs_status == "reconstructed" else "neither",
        {"confirmed": "each right-hand side of (2.7) is an elliptic (definite) quadratic form in (u, v)",
         "reconstructed": "read as 'homogeneous': each right-hand side of (2.7) is a homogeneous quadratic "
                          "form in (u, v), and none is elliptic (definite): both are indefinite",
         "corrected": "the right-hand sides of (2.7) are not homogeneous quadratic forms in (u, v)"}[rhs_status]))
    rays = similarity.ray_solutions()
    es = similarity.end_of_slip()
    ray_status = particular_ray_verdict(rays)
    out.append(erratum(
        "(2.7) particular solution", ray_status, "u = u(1)/β, v = v(1)/β (one ray)", sp.Tuple(*map(sp.Tuple, rays)),
        "a ray u = A/β, v = B/β with A, B > 0 for every μ in (0, 1] solves (2.7)" if ray_status == "confirmed" else
        note("(2.7) has the rays u = A/β, v = B/β with (A, B) = ", sp.Tuple(*map(sp.Tuple, rays)),
             ": (0, 1/(105π)) on the v axis, (1/(40μ³), 0) on the u axis, and the third has B < 0 for "
             "μ² < 14/5, i.e. for every physical μ: no ray lies inside the open quadrant u, v > 0")))
    out.append(compare(
        "(2.7) v ~ 1/beta", P["v ~ beta^-1"], es["v_beta_exponent"],
        "not all solutions behave like 1/β: for u₀ > 0, q = v/u → 0 (dq/dβ = −q u (a + bq)), the orbit "
        "ends on the u-axis ray u ∼ 1/(40μ³β), and $v ~ beta**(-14/(5*mu**2))$; in τ, u ≈ (5μ/16)(τ* − τ) and "
        "$v ~ (tau_star - tau)**(14/(5*mu**2))$. The conclusion (2.8) converges still holds (integrand ∼ 1/β²)"))
    residuals = similarity.stop_time_rate_residual()
    together = vanish_together_verdict(residuals, (du.subs(up, 0), dv.subs(_s.v, 0)),
                                       (es["u_tau_exponent"], es["v_tau_exponent"]))
    out.append(erratum(
        "(2.8) u, v vanish together", together, "simultaneously", residuals,
        "τ* = u_0 T(v_0/u_0) is finite and both u and v are positive before it (neither axis is reached "
        "earlier: v = 0 and u = 0 are invariant lines); the closed form satisfies the slip-time PDE "
        "exactly (residuals 0)" if together == "confirmed" else
        note("not shown: slip-time residuals ", sp.Tuple(*residuals), ", rates on the axes ",
             sp.Tuple(du.subs(up, 0), dv.subs(_s.v, 0)), ", end exponents ",
             sp.Tuple(es['u_tau_exponent'], es['v_tau_exponent']))))
    ce = similarity.canonical_equation()
    out.append(erratum(
        "canonical coordinates q = v/u, p = ln v", "confirmed" if not ce.has(up) else "corrected",
        "separable", ce, "dp/dq = 7(16μ + 15πq)/(q(a + bq)) depends on q only; integrated in elementary functions"))
    return out


def right_hand_side_verdict(forms: list, variables: tuple) -> str:
    """The OCR's "elliptic right-hand side" of (2.7): "confirmed" if every form is a quadratic form
    in ``variables`` that is definite (elliptic: discriminant b² − 4ac < 0), "reconstructed" if
    every one is a homogeneous quadratic form (the reading "homogeneous") but not all are
    definite, "corrected" otherwise.

    >>> x, y = sp.symbols("x y")
    >>> right_hand_side_verdict([x**2 + y**2], (x, y)), right_hand_side_verdict([x * y + y**2], (x, y))
    ('confirmed', 'reconstructed')
    """
    x, y = variables
    polys = [sp.Poly(sp.expand(f_), x, y) for f_ in forms]
    if not all(P.is_homogeneous and P.total_degree() == 2 for P in polys):
        return "corrected"
    disc = [P.coeff_monomial(x * y) ** 2 - 4 * P.coeff_monomial(x**2) * P.coeff_monomial(y**2) for P in polys]
    return "confirmed" if all(sp.simplify(d).is_negative for d in disc) else "reconstructed"


def particular_ray_verdict(rays: list, mu_range=sp.Interval.Lopen(0, 1)) -> str:
    """"The particular solution u = u(1)/β, v = v(1)/β" of (2.7), a ray inside the quadrant of the
    motion: "confirmed" iff some ray (A, B) has A > 0 and B > 0 for every μ in ``mu_range``.

    >>> mu = _s.mu
    >>> particular_ray_verdict([(1 / (40 * mu**3), 0)]), particular_ray_verdict([(1 / (40 * mu**3), 1 / mu)])
    ('corrected', 'confirmed')
    """
    mu = _s.mu

    def positive_on(expr):
        return sp.solveset(sp.sympify(expr) > 0, mu, mu_range)

    return "confirmed" if any(positive_on(A).intersect(positive_on(B)) == mu_range for A, B in rays) \
        else "corrected"


def vanish_together_verdict(residuals, axis_rates, end_exponents) -> str:
    """(2.8) "v and ω_z simultaneously vanish": "confirmed" iff the closed-form τ* satisfies the
    slip-time equation (both residuals 0: it is the time at which the motion stops), both axes are
    invariant (du/dτ = 0 at u = 0, dv/dτ = 0 at v = 0: neither speed reaches 0 alone), and both
    u ~ (τ* − τ)^a, v ~ (τ* − τ)^b end at τ* (a, b > 0).

    >>> mu = _s.mu
    >>> vanish_together_verdict((0, 0), (0, 0), (1, 14 / (5 * mu**2)))
    'confirmed'
    """
    ok = (all(is_zero(r) for r in residuals) and all(is_zero(r) for r in axis_rates)
          and all(sp.sympify(e).is_positive for e in end_exponents))
    return "confirmed" if ok else "corrected"


def section2_errata() -> list[Verdict]:
    """The errata of section 2 only (without deriving section 1's): ``errata("section2")``.

    >>> [(e.equation, e.status) for e in section2_errata() if e.status != "confirmed"]
    [('(2.2)', 'corrected'), ("(2.7) 'elliptic right-hand side'", 'reconstructed'), ('(2.7) particular solution', 'corrected'), ('(2.7) v ~ 1/beta', 'corrected')]
    """
    return errata("section2")


# =================================================================== small-μ asymptotics ===
# The paper's last paragraph: "The analytical solution can be simplified considerably using the
# smallness of the dimensionless parameter μ = ε/R by finding a solution in the form of appropriate
# asymptotic forms in μ."  No formula is printed; the record says what the derivation finds.

PRINTED_SMALL_MU = ("The analytical solution can be simplified considerably using the smallness of "
                    "the dimensionless parameter mu = eps/R by finding a solution in the form of "
                    "appropriate asymptotic forms in mu.")


@section
def _small_mu() -> list[Verdict]:
    """The closing claim, against :mod:`asymptotics` (matched expansion = expansion of the exact τ*)."""
    from ..derive import asymptotics

    asymptotics.stop_time_coefficients()  # raises if the two routes disagree
    tau = asymptotics.stop_time_asymptotic(2)
    exact_law = asymptotics.exact_law_stop_time()
    slope = {law: sp.simplify(3 * sp.pi / 7 + exact_law[law]["Psi'(0)"]) for law in exact_law}
    parts = note("confirmed, and made concrete: with $k_0 = v_0/(mu*u_0)$, $Z_0 = 15*pi*k_0/16$, "
                 "$tau_star/u_0 = 16/(5*mu) + mu*(3*pi*k_0/7 + (24/35)*log(1 + Z_0)) + mu**3*(6/245)*(6*Z_0/(1 + Z_0) "
                 "+ 4*log(1 + Z_0) + 3*log(1 + Z_0)**2 + 10*polylog(2, -Z_0)) + O(mu**5)$, uniformly in k₀ ∈ [0, ∞); "
                 "derived twice (matched expansions of (2.6), and the expansion of the exact ₂F₁ slip time) with "
                 "identical coefficients. Gauges: odd powers of μ at fixed k₀; at fixed v₀/u₀ logarithms appear "
                 "(μ⁻¹, 1, μ ln μ, μ, μ³ ln²μ, …). Three regions: slip stage τ = O(1) (v falls at 7/(3π), u frozen), "
                 "an inner layer v ∼ μu of duration O(μ), the pivot stage τ = O(1/μ) (u falls at 5μ/16, "
                 "$v ~ u**(14/(5*mu**2))$). The two leading terms "
                 "$16*u_0/(5*mu) + 3*pi*v_0/7 = 3*pi*u_0/(5*mu*M(0)) + 3*pi*v_0/(7*F(oo))$ are the same under the "
                 "exact law (1.3)/(1.5); the O(μu₀) term is not: its large-k₀ logarithm has coefficient ",
                 exact_law['pade']['log coefficient A'], " (Padé) but ", exact_law['exact']['log coefficient A'],
                 " (exact law), because (1.4) adds a 1/k term at k = ∞ that the exact F lacks; and at v₀ ≪ μu₀ the "
                 "slope $Derivative(tau_star, v_0) = 3*pi/7 + Derivative(Psi(0), k_0)$ is ", slope['pade'],
                 " (Padé) but ", slope['exact'], " (exact law, to leading order in μ), since the exact "
                 "F″(0) = M′(0) = 0.")
    from ..derive import similarity

    status, measured = small_mu_verdict(tau, similarity.stop_time())
    if status != "confirmed":
        parts = note("not confirmed: ")
    return [erratum("section 2, last paragraph (small mu)", status, PRINTED_SMALL_MU, tau, note(*parts, " ", *measured))]


def small_mu_verdict(asymptotic: sp.Expr, exact: sp.Expr, mus=("0.02", "0.01"), rate: int = 4) -> tuple[str, str]:
    """The closing claim "simplified considerably … by asymptotic forms in μ": "confirmed" iff the
    asymptotic τ* is free of the ₂F₁ of the exact τ* (simpler), and its relative error against
    the exact τ* at k0 = 1 (v0 = μ u0) falls at least like μ^rate between the two μ (an asymptotic
    form; order 2 is O(μ⁶) there).  Returns (status, what was measured).

    >>> from contensou_sym.derive import similarity
    >>> u_0, v_0, mu = _s.u_0, _s.v_0, _s.mu
    >>> status, measured = small_mu_verdict(16 * u_0 / (5 * mu) + 3 * sp.pi * v_0 / 7, similarity.stop_time())
    >>> status, plain(measured)                        # order 0: O(μ²)
    ('corrected', '(relative error at k₀ = 1: 1.18e-4 at μ = 0.02, 2.94e-5 at μ = 0.01; ratio 4.0)')
    """
    import mpmath

    from ..derive.symbols import u_0, v_0

    mu = _s.mu
    simpler = exact.has(sp.hyper) and not asymptotic.has(sp.hyper)
    fa = sp.lambdify((mu, u_0, v_0), asymptotic, "mpmath")
    fe = sp.lambdify((mu, u_0, v_0), exact, "mpmath")
    with mpmath.workdps(40):
        errs = []
        for m in mus:
            m = mpmath.mpf(m)
            e = fe(m, 1, m)
            errs.append(abs(fa(m, 1, m) - e) / e)
        falls = errs[0] >= errs[1] * (mpmath.mpf(mus[0]) / mpmath.mpf(mus[1])) ** rate
        ratio = errs[0] / errs[1] if errs[1] else "-"
        measured = note("(relative error at k₀ = 1: ", errs[0], f" at μ = {mus[0]}, ", errs[1], f" at μ = {mus[1]}; ratio ",
                        ratio, ")")
    return ("confirmed" if simpler and falls else "corrected"), measured
