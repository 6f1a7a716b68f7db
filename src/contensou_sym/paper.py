"""The paper's formulas as printed (Zhuravlev 1999, OCR copy), and the errata.

Everything in this module is *transcribed*, never used as an answer: the derivations of
:mod:`contact`, :mod:`pade`, :mod:`sphere`, … produce the results, and :func:`errata` compares
them with what is printed here.  Where the OCR copy is garbled the transcription is a
reconstruction and says so.

Each record of :func:`errata` has a ``status``:

* ``"confirmed"``      ``simplify(printed − derived) == 0``;
* ``"corrected"``      the printed formula differs from the derived one; the note says how;
* ``"reconstructed"``  the OCR text cannot be read as a formula; the note gives the reading.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

import sympy as sp

from .calculus import is_zero

ERRATA_STATUSES = ("confirmed", "corrected", "reconstructed")


@dataclass(frozen=True)
class Erratum:
    """One printed formula compared with its derivation."""

    equation: str
    status: str
    printed: object
    derived: object
    note: str


def compare(equation: str, printed, derived, note_if_differs: str, note_if_same: str = "") -> Erratum:
    """Confirmed iff ``simplify(printed - derived) == 0``; otherwise corrected with the note."""
    same = is_zero(sp.sympify(printed) - sp.sympify(derived))
    if same:
        return Erratum(equation, "confirmed", printed, derived, note_if_same)
    return Erratum(equation, "corrected", printed, derived, note_if_differs)


_SECTIONS: list[Callable[[], list[Erratum]]] = []


def section(func: Callable[[], list[Erratum]]) -> Callable[[], list[Erratum]]:
    """Register a function returning the errata of one part of the paper."""
    _SECTIONS.append(func)
    return func


@lru_cache(maxsize=None)
def _errata() -> tuple[Erratum, ...]:
    return tuple(e for sec in _SECTIONS for e in sec())


def errata() -> list[Erratum]:
    """One record per printed formula: equation, status, printed, derived, note."""
    return list(_errata())


# =================================================================== section 1 (issue 2) =====
# (filled below)

# =================================================================== section 1, Padé verdicts (issue 4) ===

# =================================================================== section 2 (issue 5) =====

# =================================================================== small-μ asymptotics (issue 6) ===
