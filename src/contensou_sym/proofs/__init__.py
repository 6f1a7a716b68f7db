"""Proofs by ball arithmetic (Arb, through python-flint): the stated error bounds as theorems.

A sampled maximum finds the peak the sample saw; an enclosure lo ≤ max |e| ≤ hi computed in balls
proves that no peak was missed.  The layer:

    ball          Arb's working precision, exact bounds of balls, SymPy expressions evaluated in balls
    polynomial    polynomials and rational functions with ball coefficients (Horner, balls or series)
    exact_law     the exact Hertz law (1.3), (1.5) from its derived closed forms, in balls, on the
                  pieces k ≤ 1 (in k), 1 ≤ k ≤ 13/5 (in y = sqrt(1 − 1/k²)), k ≥ 13/5 (in u = 1/k:
                  the exact series and a rigorous tail)
    maximum       the enclosure of max |e| by subdivision and Taylor bounds (best-first search)
    law_error     the error of a rational law or a split law against the exact law, as pieces
    fits          :func:`fit_max_error`: the fits (1.4), (1.6), relative and absolute
    ladders       every committed ladder and split law (the PROVED tables of the data files)
    uniform       the uniform-pressure two-point Padé fits (elliptic K, E in balls)

``contensou-sym verify`` runs the proofs (status ``proved``; the results are kept in the
derivation store, so the tests read them instead of proving again).  docs/proofs.md explains
how the proofs work, what they cost and how tight they are.
"""

from __future__ import annotations

from .ball import ProofError
from .fits import fit_max_error
from .maximum import Enclosure, enclose_max

__all__ = ["fit_max_error", "Enclosure", "enclose_max", "ProofError"]
