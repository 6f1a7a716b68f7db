"""The error of the reference: a quadrature that does not reach its working precision."""

from __future__ import annotations

__all__ = ["QuadratureError"]


class QuadratureError(ArithmeticError):
    """The tanh-sinh sums did not converge to the working precision within the degree cap.

    An ``ArithmeticError``: raised instead of returning a value short of the asked digits.

    >>> issubclass(QuadratureError, ArithmeticError)
    True
    >>> raise QuadratureError("θ-integral: tanh-sinh did not reach 50 digits by degree 9")
    Traceback (most recent call last):
        ...
    contensou_sym.reference.errors.QuadratureError: θ-integral: tanh-sinh did not reach 50 digits by degree 9
    """

