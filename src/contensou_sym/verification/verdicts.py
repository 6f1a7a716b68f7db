"""The one record of how a statement of the paper came out: :class:`Verdict`.

Claims of section 1 (:mod:`contensou_sym.analysis`), printed formulas compared with their
derivation (:mod:`contensou_sym.paper`) and the checks that ``contensou-sym verify`` runs
(:mod:`contensou_sym.verify`) all end in a Verdict whose status is computed, never typed in.
"""

from __future__ import annotations

from dataclasses import dataclass
from ..base.args import choice

__all__ = ["STATUSES", "Verdict"]

#: confirmed: as printed; corrected: the derivation differs (the note says how); reconstructed:
#: the printed text is garbled and was read so that it agrees; proved: a ball of interval
#: arithmetic (Arb), computed and tight, encloses the claimed value (:mod:`contensou_sym.proofs`);
#: failed: a check did not pass
STATUSES = ("confirmed", "corrected", "reconstructed", "proved", "failed")


@dataclass(frozen=True)
class Verdict:
    """``subject`` (the claim, the printed formula's equation, or the check's name), the paper's
    ``equation``, the computed ``status`` (one of :data:`STATUSES`), the evidence ``detail``,
    the two sides compared (``printed``, ``derived``) when there are two, and for a check of
    ``verify`` its run time ``seconds``.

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

    def __post_init__(self) -> None:
        choice("status", self.status, STATUSES)
