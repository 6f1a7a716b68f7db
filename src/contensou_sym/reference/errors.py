"""The error of the reference: a quadrature that does not reach its working precision."""

from __future__ import annotations

__all__ = ["QuadratureError"]


class QuadratureError(ArithmeticError):
    """The tanh-sinh sums did not converge to the working precision within the degree cap."""
