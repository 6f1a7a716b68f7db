"""The paper's fits (1.4) and (1.6), their maximum errors over k ∈ [0, ∞] proved by ball arithmetic.

(1.4) F ≈ 3πk/(8 + 3πk) and (1.6) M ≈ 3π/(16 + 15πk) are derived by
:func:`contensou_sym.derive.pade.force_pade`, :func:`~contensou_sym.derive.pade.moment_pade`;
their errors against the exact law (1.3)/(1.5) are enclosed by :func:`.maximum.enclose_max` on the
pieces of :mod:`.law_error` (the exact law from its closed forms, in balls).
"""

from __future__ import annotations

from ..base.args import choice
from ..base.store import stored
from ..derive import pade
from .law_error import KINDS, RationalLaw, pieces
from .maximum import Enclosure, enclose_max

__all__ = ["fit_max_error", "FITS"]

#: the paper's equation of each fit
FITS = {"force": "(1.4)", "moment": "(1.6)"}


def fit_max_error(quantity: str, kind: str = "rel") -> Enclosure:
    """The enclosure of max |e| over k ∈ [0, ∞] of the fit (1.4) (``quantity="force"``) or (1.6)
    (``"moment"``) against the exact law, e = fit/exact − 1 (``kind="rel"``) or fit − exact
    (``"abs"``, in units of Nf and Nfε): ``lo ≤ max |e| ≤ hi`` (exact rationals, hi − lo ≤
    1e−10·hi), the sign of e there, and ``k_intervals``/``k``, where the maximum lies."""
    choice("quantity", quantity, tuple(FITS))
    choice("kind", kind, KINDS)
    return _fit_max_error(quantity, kind)


@stored
def _fit_max_error(quantity: str, kind: str) -> Enclosure:
    fit = pade.force_pade() if quantity == "force" else pade.moment_pade()
    return enclose_max(pieces(quantity, kind, RationalLaw.of(quantity, fit)))
