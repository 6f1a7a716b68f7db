"""The committed ladders, proved: max relative error of every rational and split law, enclosed in balls.

For every law of :func:`contensou_sym.generate.ladder_laws.ladder` (two-point Padé and minimax,
F = t·P(t)/Q(t), M = (1 − t)·P(t)/Q(t) with their exact coefficients) and of
:func:`contensou_sym.generate.split_laws.split_ladder` (the exact polynomial on k ≤ 1, P(y) on
k > 1), :func:`.maximum.enclose_max` encloses max |law/exact − 1| over k ∈ [0, ∞] (the split laws:
over k > 1; they are the exact law on k ≤ 1).

The enclosures are committed as the ``PROVED`` tables of the data files (``_ladder_data.py``,
``_split_ladder_data.py``): lo rounded down and hi rounded up to :data:`DIGITS` significant digits,
the k-intervals that hold the maximisers outward to 8 digits.  The float64 kernels carry hi as
their ``max_rel`` (``numeric.law(tol)`` chooses by it); the data checks of
:mod:`contensou_sym.generate` test the tables' consistency with the sampled maxima at every
``regenerate --check``, and :func:`problems` (the ``verify`` check) proves them again.
``python -m contensou_sym.proofs.ladders`` writes both tables (about two minutes).
"""

from __future__ import annotations

import math
from decimal import Decimal
from fractions import Fraction

import sympy as sp

from ..base.store import stored
from ..derive.pade import QUANTITY_NAMES
from ..derive.rational import Law
from ..derive.split_ladder import Y
from ..generate import _ladder_data, _split_ladder_data, ladder_laws, split_laws
from .law_error import RationalLaw, SplitPolynomial, pieces
from .maximum import Enclosure, enclose_max

__all__ = ["DIGITS", "ladder_enclosure", "split_enclosure", "ladder_rows", "split_rows", "proved_row",
           "problems", "main"]

#: significant digits of lo (rounded down) and hi (rounded up) in the committed tables
DIGITS = 14
K_DIGITS = 8


def _decimal(x: Fraction, digits: int, up: bool) -> str:
    """x > 0 rounded up or down to ``digits`` significant digits, as a decimal string."""
    if x <= 0:
        raise ValueError(f"x must be positive, got {x}")
    e = math.floor(math.log10(x.numerator) - math.log10(x.denominator))
    while Fraction(10) ** e > x:
        e -= 1
    while Fraction(10) ** (e + 1) <= x:
        e += 1
    scale = Fraction(10) ** (digits - 1 - e)
    m = x * scale
    n = math.ceil(m) if up else math.floor(m)
    return str(Decimal(n).scaleb(-(digits - 1 - e))).replace("E", "e")


def proved_row(enc: Enclosure) -> tuple:
    """(lo, hi, ((k_lo, k_hi), …)) as committed: decimal strings, outward; 'inf' for k = ∞."""
    ks = tuple((_decimal(kl, K_DIGITS, False) if kl else "0", "inf" if kh is None else _decimal(kh, K_DIGITS, True))
               for kl, kh in enc.k_intervals)
    return _decimal(enc.lo, DIGITS, False), _decimal(enc.hi, DIGITS, True), ks


def ladder_enclosure(law) -> Enclosure:
    """The enclosure of max |law/exact − 1| over k ∈ [0, ∞] of a ladder law (:class:`rational.Law`)."""
    return _ladder_enclosure(law.quantity, law.family, law.n, tuple(map(str, law.num)), tuple(map(str, law.den)))


@stored
def _ladder_enclosure(name: str, family: str, n: int, num: tuple, den: tuple) -> Enclosure:
    law = Law(name, family, n, tuple(sp.sympify(c) for c in num), tuple(sp.sympify(c) for c in den))
    return enclose_max(pieces(name, "rel", RationalLaw.of(name, law.expr())))


def split_enclosure(law) -> Enclosure:
    """The enclosure of max |law/exact − 1| over k > 1 of a split law (:class:`split_ladder.SplitLaw`)."""
    return _split_enclosure(law.quantity, law.degree, tuple(map(str, law.coeffs)))


@stored
def _split_enclosure(name: str, degree: int, coeffs: tuple) -> Enclosure:
    return enclose_max(pieces(name, "rel", SplitPolynomial.of([sp.sympify(c) for c in coeffs], Y)))


def ladder_rows() -> dict:
    """{'quantity:family:n': proved row} for every committed ladder law."""
    return {f"{name}:{law.family}:{law.n}": proved_row(ladder_enclosure(law))
            for name in QUANTITY_NAMES for law in ladder_laws.ladder(name)}


def split_rows() -> dict:
    """{'quantity:degree': proved row} for every committed split law."""
    return {f"{name}:{law.degree}": proved_row(split_enclosure(law))
            for name in QUANTITY_NAMES for law in split_laws.split_ladder(name)}


def problems() -> list[str]:
    """What differs between the committed PROVED tables and the enclosures proved afresh."""
    out = []
    for table, fresh in ((getattr(_ladder_data, "PROVED", {}), ladder_rows()),
                         (getattr(_split_ladder_data, "PROVED", {}), split_rows())):
        for key, row in fresh.items():
            if key not in table:
                out.append(f"PROVED[{key!r}] missing")
            elif tuple(table[key]) != row:
                out.append(f"PROVED[{key!r}] = {table[key]!r}, proved {row!r}")
        out += [f"PROVED[{key!r}] is not a committed law" for key in table if key not in fresh]
    return out


def main(argv: list[str] | None = None) -> int:
    """``python -m contensou_sym.proofs.ladders``: prove every committed law, write both PROVED
    tables; then ``contensou-sym regenerate`` rewrites the kernels with the proved bounds."""
    import argparse

    argparse.ArgumentParser(description=main.__doc__).parse_args(argv)
    ladder_laws.write_ladder_data({**{key: getattr(_ladder_data, key) for key in ("PADE", "MINIMAX", "CERTIFIED")},
                                   "PROVED": ladder_rows()})
    split_laws.DATA_PATH.write_text(split_laws.data_source(_split_ladder_data.SPLIT, split_rows()), encoding="utf-8")
    print("wrote the PROVED tables; run `contensou-sym regenerate` to carry them into the kernels")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
