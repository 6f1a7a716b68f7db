"""mpmath's tanh-sinh rule on [−1, 1] for several integrands at once, sharing the nodes."""

from __future__ import annotations

from mpmath import mp
from mpmath.calculus.quadrature import TanhSinh

from .errors import QuadratureError

__all__ = ["TANH_SINH", "converged", "integrate", "nodes"]

TANH_SINH = TanhSinh(mp)  # mpmath's tanh-sinh rule (nodes and weights, cached per precision)


def converged(history: list, scale) -> bool:
    """Has the last tanh-sinh level of one component reached the working precision?

    The rule of mpmath's ``quad`` (Borwein, Bailey & Girgensohn): each level roughly doubles
    the number of correct digits, so with b_j = log2(|I_m − I_j| / scale) the error of I_m is
    about 2^max(b_{m−1}²/b_{m−2}, 2 b_{m−1}); converged when that is below 2^−prec.
    """
    e1 = abs(history[-1] - history[-2])
    if e1 == 0:
        return True
    e2 = abs(history[-1] - history[-3])
    if e2 == 0 or scale == 0:
        return False
    b1, b2 = mp.mag(e1) - mp.mag(scale), mp.mag(e2) - mp.mag(scale)
    if b1 >= 0 or b2 >= 0:
        return False
    return max(b1 * b1 / b2, 2 * b1) <= -mp.prec


def integrate(step_sum, n: int, what: str, absolute: tuple = ()) -> list:
    """∫_{−1}^{1} of n integrands at once, by mpmath's tanh-sinh rule, sharing the nodes.

    ``step_sum(degree)`` returns [Σ w f_i(x)] over the nodes that level ``degree`` adds
    (half of the nodes of a level are those of the previous one, as in ``mp.quad``).
    Levels are added until every component has converged to the working precision relative
    to its own size — or, for the indices in ``absolute`` (integrals that vanish), relative
    to the largest component.  Raises :class:`QuadratureError` at the degree cap instead of
    returning a poor value.
    """
    max_degree = TANH_SINH.guess_degree(mp.prec) + 2
    history: list[list] = []
    for degree in range(1, max_degree + 1):
        h = mp.ldexp(1, -degree)
        part = step_sum(degree)
        if history:
            level = [prev / 2 + h * p for prev, p in zip(history[-1], part)]
        else:
            level = [h * p for p in part]
        history.append(level)
        if degree >= 3:
            largest = max(abs(v) for v in level)
            if all(converged([hh[i] for hh in history], largest if i in absolute else abs(level[i]))
                   for i in range(n)):
                return level
    raise QuadratureError(f"{what}: tanh-sinh did not reach {mp.dps} digits by degree {max_degree}")


def nodes(degree: int) -> list:
    """The (x, w) nodes that tanh-sinh level ``degree`` adds on [−1, 1], at the working precision."""
    return TANH_SINH.get_nodes(-1, 1, degree, mp.prec)
