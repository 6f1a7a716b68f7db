"""Integration that proves its own result.

SymPy's ``integrate`` is trusted for nothing here: every antiderivative it returns is
differentiated back and compared with the integrand before it is used.  The definite
integrals of the package are all built from :func:`antiderivative` and the fundamental
theorem of calculus, so a wrong antiderivative cannot slip through silently.
"""

from __future__ import annotations

import sympy as sp


class DerivationError(RuntimeError):
    """A symbolic step failed its own check (e.g. d/dx of an antiderivative ≠ integrand)."""


def is_zero(expr: sp.Expr) -> bool:
    """True when ``expr`` simplifies to exactly 0 (``simplify(expr) == 0``); matrices elementwise."""
    expr = sp.sympify(expr)
    if isinstance(expr, sp.MatrixBase):
        return all(is_zero(e) for e in expr)
    if expr == 0:
        return True
    return sp.simplify(expr) == 0 or sp.simplify(sp.expand_trig(sp.expand(expr))) == 0


def antiderivative(integrand: sp.Expr, var: sp.Symbol) -> sp.Expr:
    """An antiderivative G of ``integrand`` in ``var``, checked: ``simplify(G' - integrand) == 0``.

    Raises :class:`DerivationError` if SymPy returns an unevaluated integral or a function
    whose derivative is not the integrand.
    """
    G = sp.integrate(integrand, var)
    if G.has(sp.Integral):
        raise DerivationError(f"SymPy could not integrate {integrand} in {var}")
    if not is_zero(sp.diff(G, var) - integrand):
        raise DerivationError(f"d/d{var} of the antiderivative {G} is not {integrand}")
    return G


def definite_integral(integrand: sp.Expr, var: sp.Symbol, lower: sp.Expr, upper: sp.Expr) -> sp.Expr:
    """∫_lower^upper integrand d var = G(upper) − G(lower) with G a checked antiderivative.

    G must be continuous on the interval; the callers use it only where the integrand is
    smooth on the closed interval (the endpoints of the Hertz chords, the θ-ranges).
    """
    G = antiderivative(integrand, var)
    return sp.simplify(G.subs(var, upper) - G.subs(var, lower))
