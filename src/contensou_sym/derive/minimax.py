"""Minimax polynomials for float64 kernels: linear Remez on the relative error, and its located maximum.

A kernel piece approximates a function f > 0 on [a, b] by a polynomial in z = x − c (c the centre
of the piece: the Horner sum in z is well conditioned where the powers of x would cancel),

    P(x) = Σ_{j=0}^{d} p_j (x − c)^j,      e(x) = P(x)/f(x) − 1,

with max |e| over [a, b] as small as degree d allows (:func:`remez`: the exchange algorithm, each
step one linear solve of P(x_i) = f(x_i)(1 + (−1)^i E) at d + 1 reference points), optionally
with P(b) = f(b) exactly (an end value the kernel must reproduce, such as F(∞) = 1), which leaves
d + 1 equations for the d + 1 reference points and E.

The kernel evaluates P with its coefficients rounded once to float64, so the error that matters is
that of the rounded polynomial (exact rationals): :func:`located_maximum` finds every interior
extremum of e (sign changes of e' on a dense Chebyshev grid, each refined by a bracketing root
finder at ``dps`` digits) and the ends, and checks that no sample of a second grid exceeds the
largest one.  This is the ladders' standard (:mod:`contensou_sym.derive.split_ladder`): a located
maximum, not a proof that nothing larger lies between the samples.

``f`` is given as a callable ``f(x, dps) -> (f(x), f'(x))`` in mpmath.
"""

from __future__ import annotations

from typing import Callable, Sequence

import mpmath

__all__ = ["remez", "alternant", "relative_error", "located_maximum", "located_maximum_of", "chebyshev_grid", "rounded"]

Target = Callable[[mpmath.mpf, int], tuple]


def chebyshev_grid(a, b, n: int) -> list[mpmath.mpf]:
    """n − 1 Chebyshev points of [a, b] (clustered at both ends), the ends excluded:
    x_i = a + (b − a)(1 − cos(iπ/n))/2, i = 1 … n − 1.

    >>> [mpmath.nstr(x, 12) for x in chebyshev_grid(0, 1, 4)]     # (2 − √2)/4, 1/2, (2 + √2)/4
    ['0.146446609407', '0.5', '0.853553390593']
    """
    a, b = mpmath.mpf(a), mpmath.mpf(b)
    return [a + (b - a) * (1 - mpmath.cospi(mpmath.mpf(i) / n)) / 2 for i in range(1, n)]


def _poly(p: Sequence, z) -> tuple:
    """(P(z), P'(z)) by Horner."""
    v, dv = mpmath.mpf(0), mpmath.mpf(0)
    for c in reversed(p):
        dv = dv * z + v
        v = v * z + c
    return v, dv


def relative_error(f: Target, p: Sequence, centre, x, dps: int) -> tuple[mpmath.mpf, mpmath.mpf]:
    """(e(x), e'(x)), e = P/f − 1, P(x) = Σ p_j (x − centre)^j.

    The Taylor polynomial 1 + x of exp at x = 1: e = 2/e − 1, e' = (P'f − Pf')/f² = −1/e.

    >>> exp = lambda x, dps: (mpmath.exp(x), mpmath.exp(x))
    >>> e, de = relative_error(exp, [1, 1], 0, 1, 30)
    >>> mpmath.nstr(e, 15), mpmath.nstr(de, 15)
    ('-0.264241117657115', '-0.367879441171442')
    >>> mpmath.nstr(2 / mpmath.e - 1, 15), mpmath.nstr(-1 / mpmath.e, 15)
    ('-0.264241117657115', '-0.367879441171442')
    """
    with mpmath.workdps(dps):
        x = mpmath.mpf(x)
        F, dF = f(x, dps)
        P, dP = _poly([mpmath.mpf(c) for c in p], x - mpmath.mpf(centre))
        return P / F - 1, (dP * F - P * dF) / F**2


def _extrema(f: Target, p: Sequence, centre, a, b, dps: int, n: int, cache: dict,
             ends: tuple[bool, bool]) -> list[tuple]:
    """Every local extremum (x, e) of e on [a, b]: the ends selected by ``ends`` and the interior
    sign changes of e' on the grid, refined by a bracketing root finder."""
    xs = chebyshev_grid(a, b, n)
    pts = [mpmath.mpf(a)] + xs + [mpmath.mpf(b)]
    ders = []
    for x in xs:
        if x not in cache:
            cache[x] = f(x, dps)
        F, dF = cache[x]
        P, dP = _poly(p, x - centre)
        ders.append((dP * F - P * dF) / F**2)
    out = []
    if ends[0]:
        out.append((pts[0], relative_error(f, p, centre, pts[0], dps)[0]))
    for i in range(len(xs) - 1):
        if ders[i] == 0 or ders[i] * ders[i + 1] < 0:
            if ders[i] == 0:
                xr = xs[i]
            else:
                xr = mpmath.findroot(lambda xx: relative_error(f, p, centre, xx, dps)[1], (xs[i], xs[i + 1]),
                                     solver="anderson")
            out.append((xr, relative_error(f, p, centre, xr, dps)[0]))
    if ends[1]:
        out.append((pts[-1], relative_error(f, p, centre, pts[-1], dps)[0]))
    return out


def alternant(points: Sequence[tuple], m: int) -> list[tuple]:
    """The Remez exchange: of the extrema ``points`` (x, e), in order of x, the m with alternating
    signs of e, keeping the largest |e| of each run of one sign and dropping the smaller end while
    there are more than m; points where e vanishes (|e| ≤ 10⁻¹² max |e|: ends where e = 0 by
    design) take no part.

    >>> alternant([(0, 0.0), (1, 0.5), (2, 0.8), (3, -0.9), (4, 0.7), (5, -0.1)], 3)
    [(2, 0.8), (3, -0.9), (4, 0.7)]
    """
    top = max(abs(e) for _, e in points)
    merged: list = []
    for pt in (pt for pt in points if abs(pt[1]) > top * 1e-12):
        if merged and mpmath.sign(merged[-1][1]) == mpmath.sign(pt[1]):
            if abs(pt[1]) > abs(merged[-1][1]):
                merged[-1] = pt
        else:
            merged.append(pt)
    while len(merged) > m:
        merged.pop(0 if abs(merged[0][1]) < abs(merged[-1][1]) else -1)
    return merged


def remez(f: Target, a, b, degree: int, centre, fix_end: object = None, dps: int = 50, n: int = 800,
          maxiter: int = 30) -> tuple[list[mpmath.mpf], mpmath.mpf]:
    """(p_0 … p_d, levelled error E) of the polynomial of ``degree`` in z = x − centre minimising
    max |P/f − 1| on [a, b]; with ``fix_end`` (the exact value f(b)) P(b) = fix_end is imposed.

    Each step solves P(x_i) − (−1)^i E f(x_i) = f(x_i) at the d + 1 reference points (and
    P(b) = fix_end), then exchanges the reference for the alternating extrema of the error.

    The best line for sqrt on [1/4, 1] in relative error is known in closed form: P = α(x + 1/2)
    (equal errors at both ends), α = 12 − 8√2 (the error −E at the minimum of P/√x, x = 1/2),
    E = 17 − 12√2 = (√2 − 1)⁴:

    >>> sqrt = lambda x, dps: (mpmath.sqrt(x), 1 / (2 * mpmath.sqrt(x)))
    >>> p, E = remez(sqrt, 0.25, 1, 1, 0, dps=30, n=100)
    >>> [mpmath.nstr(c, 20) for c in p], mpmath.nstr(E, 20)
    (['0.34314575050761980479', '0.68629150101523960959'], '0.02943725152285941438')
    >>> with mpmath.workdps(30):
    ...     r2 = mpmath.sqrt(2)
    ...     [abs(x - y) < 1e-29 for x, y in zip(p + [E], [6 - 4 * r2, 12 - 8 * r2, 17 - 12 * r2])]
    [True, True, True]

    With ``fix_end``: :func:`contensou_sym.derive.hertz_fits.fit`.
    """
    with mpmath.workdps(dps):
        a, b, c = mpmath.mpf(a), mpmath.mpf(b), mpmath.mpf(centre)
        m = degree + 1 if fix_end is not None else degree + 2  # reference points
        ref = [a + (b - a) * (1 - mpmath.cospi(mpmath.mpf(i) / (m if fix_end is not None else m - 1))) / 2
               for i in range(m)]
        cache: dict = {}
        E = mpmath.mpf(0)
        p: list = []
        for _ in range(maxiter):
            rows, rhs = [], []
            for i, x in enumerate(ref):
                F = cache[x][0] if x in cache else f(x, dps)[0]
                rows.append([(x - c) ** j for j in range(degree + 1)] + [-((-1) ** i) * F])
                rhs.append(F)
            if fix_end is not None:
                rows.append([(b - c) ** j for j in range(degree + 1)] + [0])
                rhs.append(mpmath.mpf(fix_end))
            sol = mpmath.lu_solve(mpmath.matrix(rows), mpmath.matrix(rhs))
            p, E = [sol[j] for j in range(degree + 1)], sol[degree + 1]
            ext = _extrema(f, p, c, a, b, dps, n, cache, (True, fix_end is None))
            emax = max(abs(e) for _, e in ext)
            merged = alternant(ext, len(ref))
            if abs(emax - abs(E)) <= mpmath.mpf(10) ** -8 * abs(E):
                break
            if len(merged) < len(ref):
                raise ArithmeticError(f"Remez, degree {degree}: {len(merged)} alternation points of {len(ref)}")
            ref = [x for x, _ in merged]
        return p, abs(E)


def rounded(p: Sequence) -> tuple[float, ...]:
    """The coefficients rounded once to float64 (mpmath rounds to nearest, ties to even).

    >>> with mpmath.workdps(30):                  # 1 + 2⁻⁵³ and 1 + 3·2⁻⁵³: ties, to the even neighbour
    ...     c = [1 + mpmath.mpf(2)**-53, 1 + 3 * mpmath.mpf(2)**-53, mpmath.mpf(1) / 3]
    >>> rounded(c), 1 + 2.0**-51
    ((1.0, 1.0000000000000004, 0.3333333333333333), 1.0000000000000004)
    """
    return tuple(float(mpmath.mpf(c)) for c in p)


def located_maximum(f: Target, p: Sequence[float], centre, a, b, dps: int = 50, n: int = 1500) -> tuple[str, str]:
    """(signed max of e = P/f − 1 over [a, b], x where it occurs) as 20-digit strings, for the
    float64 coefficients ``p`` taken as exact: every local extremum located (the ends and the
    sign changes of e' on a Chebyshev grid of n points, refined), and no sample of a second
    grid of n/3 points larger (ArithmeticError otherwise).

    The best line for sqrt on [1/4, 1] (:func:`remez`), E = 17 − 12√2: exact, its error
    equioscillates (−E at x = 1/2); rounded to float64, the largest error moves by less than 10⁻¹⁷:

    >>> sqrt = lambda x, dps: (mpmath.sqrt(x), 1 / (2 * mpmath.sqrt(x)))
    >>> p, E = remez(sqrt, 0.25, 1, 1, 0, dps=30, n=100)
    >>> located_maximum(sqrt, p, 0, 0.25, 1, dps=30, n=60)
    ('-0.02943725152285941438', '0.5')
    >>> located_maximum(sqrt, rounded(p), 0, 0.25, 1, dps=30, n=60)
    ('0.029437251522859420039', '0.25')
    """
    with mpmath.workdps(dps):
        pm = [mpmath.mpf(c) for c in p]
        c = mpmath.mpf(centre)
        ext = _extrema(f, pm, c, a, b, dps, n, {}, (True, True))
        best = max(ext, key=lambda pt: abs(pt[1]))
        worst = max(abs(relative_error(f, pm, c, x, dps)[0]) for x in chebyshev_grid(a, b, n // 3 + 1))
        if worst > abs(best[1]) * (1 + mpmath.mpf(10) ** -10):
            raise ArithmeticError("a sample exceeds every located extremum")
        return mpmath.nstr(best[1], 20), mpmath.nstr(best[0], 20)


def located_maximum_of(f: Target, approx: Callable, points: Sequence, check: Sequence, dps: int = 50) -> tuple[str, str]:
    """(signed max of e = approx/f − 1, x where it occurs) as 20-digit strings, for any
    approximant ``approx(x) -> (value, derivative)``: every local extremum located on the sorted
    ``points`` (the ends, the sign changes of e' refined by a bracketing root finder), and no
    sample of ``check`` larger (ArithmeticError otherwise).

    The Padé approximant r = (1 + x/2)/(1 − x/2) of exp on [0, 1]: e = r·e⁻ˣ − 1 = x³/12 + O(x⁴)
    increases (d ln(r·e⁻ˣ)/dx = 1/(1 − x²/4) − 1 ≥ 0), largest at x = 1, 3/e − 1:

    >>> exp = lambda x, dps: (mpmath.exp(x), mpmath.exp(x))
    >>> pade = lambda x: ((1 + x / 2) / (1 - x / 2), 1 / (1 - x / 2)**2)
    >>> located_maximum_of(exp, pade, [i / 10 for i in range(11)], [i / 37 for i in range(38)], dps=30)
    ('0.10363832351432696479', '1.0')
    >>> with mpmath.workdps(30):
    ...     mpmath.nstr(3 / mpmath.e - 1, 20)
    '0.10363832351432696479'
    """
    def e(x):
        with mpmath.workdps(dps):
            F, dF = f(x, dps)
            P, dP = approx(x)
            return P / F - 1, (dP * F - P * dF) / F**2

    with mpmath.workdps(dps):
        xs = sorted(mpmath.mpf(x) for x in points)
        vals = [e(x) for x in xs]
        ext = [(xs[0], vals[0][0]), (xs[-1], vals[-1][0])]
        for i in range(len(xs) - 1):
            d0, d1 = vals[i][1], vals[i + 1][1]
            if d0 == 0 or d0 * d1 < 0:
                xr = xs[i] if d0 == 0 else mpmath.findroot(lambda x: e(x)[1], (xs[i], xs[i + 1]), solver="anderson")
                ext.append((xr, e(xr)[0]))
        best = max(ext, key=lambda pt: abs(pt[1]))
        worst = max(abs(e(mpmath.mpf(x))[0]) for x in check)
        if worst > abs(best[1]) * (1 + mpmath.mpf(10) ** -10):
            raise ArithmeticError("a sample exceeds every located extremum")
        return mpmath.nstr(best[1], 20), mpmath.nstr(best[0], 20)
