"""Integration that proves its own result.

SymPy's ``integrate`` is trusted for nothing here: every antiderivative it returns is
differentiated back and compared with the integrand before it is used.  The definite
integrals of the package are all built from :func:`antiderivative` and the fundamental
theorem of calculus, so a wrong antiderivative cannot slip through silently.
"""

from __future__ import annotations

import sympy as sp


class DerivationError(RuntimeError):
    """A symbolic step failed its own check (e.g. d/dx of an antiderivative ≠ integrand).

    >>> x, m = sp.Symbol("x", real=True), sp.Symbol("m", positive=True)
    >>> elliptic_antiderivative(sp.sin(x) / sp.sqrt(1 - m * sp.sin(x)**2), x, m)
    Traceback (most recent call last):
        ...
    contensou_sym.derive.calculus.DerivationError: sin(x)/sqrt(-m*sin(x)**2 + 1) is not R(sin²x)/sqrt(1 − m sin²x): odd in sin
    """


def is_zero(expr: sp.Expr) -> bool:
    """True when ``expr`` simplifies to exactly 0 (``simplify(expr) == 0``); matrices elementwise.

    >>> x = sp.Symbol("x", real=True)
    >>> is_zero(sp.sin(x)**2 + sp.cos(x)**2 - 1), is_zero(sp.sin(x))
    (True, False)
    """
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

    >>> x = sp.Symbol("x", real=True)
    >>> antiderivative(x * sp.exp(x), x)
    (x - 1)*exp(x)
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

    >>> x = sp.Symbol("x", real=True)
    >>> definite_integral(sp.sqrt(1 - x**2), x, -1, 1)
    pi/2
    """
    G = antiderivative(integrand, var)
    return sp.simplify(G.subs(var, upper) - G.subs(var, lower))


def _on_the_curve(expr: sp.Expr, var: sp.Symbol, m: sp.Expr) -> tuple[sp.Expr, sp.Expr, tuple]:
    """expr(var) as N/D, N a polynomial in s = sin, c = cos, d = sqrt(1 − m s²) reduced modulo
    c² + s² − 1 and d² + m s² − 1 (a Gröbner basis: the leading terms c², d² are coprime), so N is
    the unique normal form: expr ≡ 0 iff N = 0."""
    s_, c_, d_ = sp.Dummy("s"), sp.Dummy("c"), sp.Dummy("d")
    square = sp.expand(1 - m * sp.sin(var) ** 2)

    def ratio(e: sp.Expr) -> sp.Expr:
        return sp.cancel(e.base / square)

    def is_root(e: sp.Expr) -> bool:  # (c·(1 − m sin²))^(j/2) with c free of var
        return bool(e.is_Pow and e.exp.is_Rational and e.exp.q == 2 and e.base.has(var)
                    and not ratio(e).has(var))

    e = expr.replace(is_root, lambda e: ratio(e) ** e.exp * d_ ** (2 * e.exp))
    e = e.subs({sp.sin(var): s_, sp.cos(var): c_})
    if e.has(var):
        raise DerivationError(f"{expr} is not algebraic in sin, cos and sqrt(1 − m sin²) of {var}")
    num, den = sp.fraction(sp.cancel(sp.together(e)))
    relations = [c_**2 + s_**2 - 1, d_**2 + m * s_**2 - 1]
    _, rem = sp.reduced(sp.expand(num), relations, c_, d_, s_)
    return sp.expand(rem), den, (s_, c_, d_)


def elliptic_antiderivative(integrand: sp.Expr, var: sp.Symbol, m: sp.Expr) -> sp.Expr:
    """An antiderivative of R(sin²var)/sqrt(1 − m sin²var) (R a polynomial), checked.

    The ansatz (Legendre's reduction of the elliptic integrals of the second kind)

        G = A·E(var | m) + B·F(var | m) + sin·cos·sqrt(1 − m sin²)·S(sin²),

    with E(φ|m) = ∫_0^φ sqrt(1 − m sin²), F(φ|m) = ∫_0^φ 1/sqrt(1 − m sin²) (SymPy's
    ``elliptic_e(φ, m)``, ``elliptic_f(φ, m)``, parameter m = k²) and S a polynomial, is linear in
    the unknowns A, B and the coefficients of S; G'·sqrt(1 − m sin²) is a polynomial in sin², which
    is matched with R.  The result is differentiated back and compared with the integrand exactly
    (normal form modulo cos² + sin² = 1 and d² = 1 − m sin², d the root).  Raises
    :class:`DerivationError` if the integrand is not of that form or the check fails.

    >>> x, m = sp.Symbol("x", real=True), sp.Symbol("m", positive=True)
    >>> elliptic_antiderivative(sp.sin(x)**2 / sp.sqrt(1 - m * sp.sin(x)**2), x, m)
    -elliptic_e(x, m)/m + elliptic_f(x, m)/m
    """
    s = sp.Dummy("s")
    root = sp.sqrt(1 - m * sp.sin(var) ** 2)
    num, den, (s_, c_, d_) = _on_the_curve(integrand * root, var, m)
    if num.has(c_, d_) or den.has(c_, d_, s_):
        raise DerivationError(f"{integrand} is not R(sin²{var})/sqrt(1 − m sin²{var}), R a polynomial")
    R = sp.expand(num / den)
    if any(e % 2 for (e,) in sp.Poly(R, s_).monoms()):
        raise DerivationError(f"{integrand} is not R(sin²{var})/sqrt(1 − m sin²{var}): odd in sin")
    R = R.subs(s_, sp.sqrt(s))
    degree = max(sp.degree(R, s), 2)
    coeffs = sp.symbols(f"b0:{degree - 1}", cls=sp.Dummy)
    A, B = sp.Dummy("A"), sp.Dummy("B")
    S = sum(c * s**i for i, c in enumerate(coeffs))
    delta = 1 - m * s
    # d/dvar [sin cos root S(sin²)] · root, with cos² = 1 − s, sin² = s
    poly = A * delta + B + ((1 - 2 * s) * delta * S - m * s * (1 - s) * S
                            + 2 * s * (1 - s) * delta * sp.diff(S, s))
    equations = sp.Poly(sp.expand(poly - R), s).all_coeffs()
    solution = sp.solve(equations, [A, B, *coeffs], dict=True)
    if len(solution) != 1:
        raise DerivationError(f"no Legendre reduction of {integrand}")
    sol = solution[0]
    G = (sol.get(A, 0) * sp.elliptic_e(var, m) + sol.get(B, 0) * sp.elliptic_f(var, m)
         + sp.sin(var) * sp.cos(var) * root * S.subs(sol).subs(s, sp.sin(var) ** 2))
    if _on_the_curve(sp.diff(G, var) - integrand, var, m)[0] != 0:
        raise DerivationError(f"d/d{var} of the elliptic antiderivative {G} is not {integrand}")
    return G
