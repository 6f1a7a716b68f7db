"""The one record of how a statement of the paper came out: :class:`Verdict`.

Claims of section 1 (:mod:`contensou_sym.analysis`), printed formulas compared with their
derivation (:mod:`contensou_sym.paper`) and the checks that ``contensou-sym verify`` runs
(:mod:`contensou_sym.verify`) all end in a Verdict whose status is computed, never typed in.
"""

from __future__ import annotations

from dataclasses import dataclass
from ..base.args import choice

__all__ = ["STATUSES", "Verdict", "Number", "note", "plain", "encode_note", "decode_note"]

#: confirmed: as printed; corrected: the derivation differs (the note says how); reconstructed:
#: the printed text is garbled and was read so that it agrees; proved: a ball of interval
#: arithmetic (Arb), computed and tight, encloses the claimed value (:mod:`contensou_sym.proofs`);
#: failed: a check did not pass
STATUSES = ("confirmed", "corrected", "reconstructed", "proved", "failed")


@dataclass(frozen=True)
class Verdict:
    """``subject`` (the claim, the printed formula's equation, or the check's name), the paper's
    ``equation``, the computed ``status`` (one of :data:`STATUSES`), the evidence ``detail``,
    the two sides compared (``printed``, ``derived``) when there are two, for a check of
    ``verify`` its run time ``seconds``, and the evidence as structured parts ``note`` (see
    :func:`note`: text, expressions, numbers), of which ``detail`` is the plain text.

    >>> v = Verdict("F(k) for k <= 1", "(1.3)", "confirmed", "(3π/32) k (4 − k²), as printed")
    >>> v.status, v.equation
    ('confirmed', '(1.3)')
    >>> Verdict("F(k) for k <= 1", "(1.3)", "ok")
    Traceback (most recent call last):
        ...
    ValueError: status must be one of 'confirmed', 'corrected', ..., got 'ok'
    """

    subject: str
    equation: str
    status: str
    detail: str = ""
    printed: object = None
    derived: object = None
    seconds: float = 0.0
    note: tuple = ()

    def __post_init__(self) -> None:
        choice("status", self.status, STATUSES)


@dataclass(frozen=True)
class Number:
    """A measured number shown with ``digits`` significant digits (``value`` a float or mpf).

    >>> str(Number(1 / 3)), str(Number(1 / 3, 5)), str(Number(2.5e-9))
    ('0.333', '0.33333', '2.5e-9')
    """

    value: object
    digits: int = 3

    def __str__(self) -> str:
        import mpmath

        v = self.value
        if isinstance(v, float) and (v != v or v in (float("inf"), float("-inf"))):
            return str(v)
        return mpmath.nstr(mpmath.mpf(v), self.digits, min_fixed=-3, max_fixed=5)


def note(*parts) -> tuple:
    """The evidence of a verdict as parts: ``str`` is prose, in which ``$...$`` encloses a formula
    in SymPy's syntax (the symbols of :mod:`contensou_sym.symbols` by name); a float or mpf is a
    measured number (3 significant digits; :class:`Number` for another count); anything else is
    an exact value or expression (SymPy).  Empty strings are dropped.

    >>> import sympy as sp
    >>> note("F(0) = ", sp.Integer(0), "", ", error ", 1.5e-17)
    ('F(0) = ', 0, ', error ', 1.5e-17)
    """
    return tuple(p for p in parts if not (isinstance(p, str) and not p))


def plain(parts) -> str:
    """The plain text of a note (``$`` marks dropped, expressions in SymPy's text form).

    >>> import sympy as sp
    >>> plain(("$F(1)$ = ", 9 * sp.pi / 32, ", error ", Number(1.5e-17)))
    'F(1) = 9*pi/32, error 1.5e-17'
    """
    if isinstance(parts, str):
        return parts.replace("$", "")
    out = []
    for p in parts:
        if isinstance(p, str):
            out.append(p.replace("$", ""))
        elif isinstance(p, Number):
            out.append(str(p))
        elif isinstance(p, float) or type(p).__name__ == "mpf":
            out.append(str(Number(p)))
        else:
            out.append(str(p))
    return "".join(out)


def encode_note(parts) -> list:
    """A note as JSON data: text stays text; a number is ``{"number": repr, "digits": n}``; an
    expression ``{"expr": srepr}`` (read back exactly by :func:`decode_note`).

    >>> import sympy as sp
    >>> encode_note(("F(0) = ", sp.Integer(0), ", error ", 1.5e-17))
    ['F(0) = ', {'expr': 'Integer(0)'}, ', error ', {'number': '1.5e-17', 'digits': 3}]
    """
    import sympy as sp

    out = []
    for p in parts:
        if isinstance(p, str):
            out.append(p)
        elif isinstance(p, Number) or isinstance(p, float) or type(p).__name__ == "mpf":
            n = p if isinstance(p, Number) else Number(p)
            out.append({"number": str(n.value) if type(n.value).__name__ == "mpf" else repr(float(n.value)),
                        "digits": n.digits})
        else:
            out.append({"expr": sp.srepr(sp.sympify(p))})
    return out


def decode_note(data) -> tuple:
    """The parts of a note from :func:`encode_note`'s data.

    >>> decode_note(['F(0) = ', {'expr': 'Integer(0)'}, ', error ', {'number': '1.5e-17', 'digits': 3}])
    ('F(0) = ', 0, ', error ', Number(value=1.5e-17, digits=3))
    """
    import sympy as sp

    out = []
    for p in data:
        if isinstance(p, str):
            out.append(p)
        elif "number" in p:
            out.append(Number(float(p["number"]), p["digits"]))
        else:
            out.append(sp.sympify(p["expr"]))
    return tuple(out)
