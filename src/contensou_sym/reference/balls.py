"""Enclosures of the friction law from first principles: the θ-quadrature of the chord moments in Arb.

The model and its coordinates are those of :mod:`.law` (lines through the instantaneous centre I at
angle θ; the chord r = m + a t, t ∈ [−1, 1], m = k cos θ, a = sqrt(1 − k² sin²θ); σ dA = σ a dt dr…).
Along a chord only t varies, and the pressure is σ = (3/2π) a sqrt(1 − t²) (Hertz) or 1/π (uniform),
so the chord integrals are the moments of the weight e(t) = sqrt(1 − t²) or 1 on [−1, 1]:

    c_j = ∫ e(t) t^j dt = B((j + 1)/2, 3/2) (Hertz: π/2, 0, π/8),   2/(j + 1) (uniform), j even,

computed here from Euler's Beta function (Arb's Γ).  With W = A a^(1+h) (A = 3/2π, h = 1 for Hertz;
A = 1/π, h = 0 uniform: σ's amplitude times dr = a dt) the densities per unit θ are

    F: W cos θ · m c_0,     M: W · a² c_2,     M_h: W · (m² c_0 + a² c_2),

(F from the slip direction (−sin θ, cos θ) projected on the slip of C, M the lever (P − C)·(P − I) =
r(r − m) = r a t, M_h the lever |P − I| = |r|), and the θ-integrals are Arb's rigorous quadrature
(``acb.integral``: Gauss–Legendre on adaptively bisected intervals, with an error bound from the
integrand on complex ellipses around each interval):

* k ≤ 1: θ ∈ [0, π] (every line through I is a chord), = 2∫_0^{π/2} (the densities are even
  about π/2); at k = 1 the uniform a = |cos θ| is taken as cos θ there (analytic);
* k > 1: θ ∈ [−θ*, θ*], θ* = asin(1/k), = 2∫_0^{θ*}: Hertz in θ = θ* x, x ∈ [0, 1] (the densities are
  polynomials in cos θ, sin θ: entire); uniform after sin φ = k sin θ, where a = cos φ and
  dθ = cos φ dφ/(k cos θ), cos θ = sqrt(1 − sin²φ/k²): analytic on φ ∈ [0, π/2] (the square root
  of a at the end θ* is absorbed);
* k = 0: F = 0; k = ∞: F = 1, M = 0 (the limits of the model: pure translation), M_h = ∞ (raises).

Nothing is shared with the derivation: no closed form, only the model and Arb.  The result is a
ball (``flint.arb``) of relative radius ≤ 10^−(dps−3); where Arb cannot make it that tight (k so near
1 that the branch cannot be told from the input's ball, M_h at k = ∞) :class:`QuadratureError` or
ValueError is raised instead of returning a wide ball.
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

from flint import acb, arb, ctx, fmpq
from mpmath import mp, mpf

from .errors import QuadratureError

__all__ = ["friction_balls", "exact_ball", "working_bits"]


def working_bits(dps: int) -> int:
    """Arb's working precision for a result good to dps digits: dps·log2(10) + 30 bits."""
    return int(dps * 3.3219280948873626) + 30


def exact_ball(x: object) -> tuple[arb, Fraction | None]:
    """(ball, exact value or None for ∞) of a number the reference accepts: int, float and mpf are
    exact binary numbers; a decimal string is the rational it spells (its ball at the working
    precision); 'inf' and float inf are ∞."""
    if isinstance(x, str):
        s = x.strip().lower()
        if s in ("inf", "+inf", "infinity"):
            return arb("inf"), None
        q = Fraction(s)
    elif isinstance(x, mpf):
        if mp.isinf(x):
            return arb("inf"), None
        man, exp = x.man_exp
        q = Fraction(int(man)) * Fraction(2) ** int(exp) if man else Fraction(0)
    elif isinstance(x, float):
        if x == float("inf"):
            return arb("inf"), None
        q = Fraction(x)
    else:
        q = Fraction(x)
    return arb(fmpq(q.numerator, q.denominator)), q


def _moments(pressure: str) -> tuple[arb, arb]:
    """(c_0, c_2): the chord moments ∫ e(t) dt, ∫ e(t) t² dt over [−1, 1]."""
    if pressure == "uniform":
        return arb(2), arb(2) / 3
    three_halves = arb(3) / 2
    c0, c2 = ((arb(j + 1) / 2).gamma() * three_halves.gamma() / ((arb(j + 1) / 2) + three_halves).gamma()
              for j in (0, 2))
    return c0, c2


def _densities(k, c, s, a, pressure: str, moments) -> tuple:
    """(F, M, M_h) per unit θ on the line at angle θ (cos θ = c, sin θ = s, half-chord a)."""
    c0, c2 = moments
    amp = 3 / (2 * arb.pi()) if pressure == "hertz" else 1 / arb.pi()
    W = amp * a * a if pressure == "hertz" else amp * a
    m = k * c
    return W * c * m * c0, W * a * a * c2, W * (m * m * c0 + a * a * c2)


def _integrals(k: arb, side: str, pressure: str, moments, rel_bits: int) -> list[arb]:
    """The three θ-integrals (F, M, M_h) on the branch ``side`` ("inner": k ≤ 1, "one": k = 1,
    "outer": k > 1)."""
    out = []
    for which in range(3):
        if side in ("inner", "one"):
            def f(x, analytic, which=which):
                c, s = x.cos(), x.sin()
                if side == "one":
                    a = c
                elif pressure == "hertz":
                    a = None
                else:
                    a = (1 - k * k * s * s).sqrt(analytic=analytic)
                if a is None:  # Hertz: the densities need a² only
                    a2 = 1 - k * k * s * s
                    return _hertz_even(k, c, a2, moments)[which]
                return _densities(k, c, s, a, pressure, moments)[which]
            value = 2 * acb.integral(f, 0, arb.pi() / 2, rel_tol=arb(2) ** -rel_bits, abs_tol=arb(0))
        elif pressure == "hertz":
            theta_star = (1 / k).asin()

            def f(x, analytic, which=which):
                th = theta_star * x
                c, s = th.cos(), th.sin()
                ks = k * s
                return _hertz_even(k, c, (1 - ks) * (1 + ks), moments)[which] * theta_star
            value = 2 * acb.integral(f, 0, 1, rel_tol=arb(2) ** -rel_bits, abs_tol=arb(0))
        else:
            def f(x, analytic, which=which):
                cp, sp_ = x.cos(), x.sin()
                s = sp_ / k
                c = (1 - s * s).sqrt(analytic=analytic)
                return _densities(k, c, s, cp, pressure, moments)[which] * cp / (k * c)
            value = 2 * acb.integral(f, 0, arb.pi() / 2, rel_tol=arb(2) ** -rel_bits, abs_tol=arb(0))
        out.append(value)
    return out


def _hertz_even(k, c, a2, moments) -> tuple:
    """The Hertz densities from a² (they are polynomials in a²): (3/2π) a² [cos θ m c_0, a² c_2, m² c_0 + a² c_2]."""
    c0, c2 = moments
    W = 3 / (2 * arb.pi()) * a2
    m = k * c
    return W * c * m * c0, W * a2 * c2, W * (m * m * c0 + a2 * c2)


@lru_cache(maxsize=256)
def _friction_balls(k: object, dps: int, pressure: str) -> tuple:
    bits = working_bits(dps)
    with ctx.workprec(bits):
        kb, q = exact_ball(k)
        if q is None:       # k = ∞: pure translation
            return arb(1), arb(0), None
        side = "inner" if q < 1 else ("one" if q == 1 else "outer")
        if side == "outer" and not kb > 1 or side == "inner" and not kb < 1:
            raise QuadratureError(f"k = {k!r} is too close to 1 for a ball of {bits} bits to tell the branch")
        values = _integrals(kb, side, pressure, _moments(pressure), bits - 10)
        reals = []
        for v in values:
            if not v.imag.contains(0) or not v.real.is_finite():
                raise QuadratureError(f"the θ-quadrature at k = {k!r} gave {v}")
            reals.append(v.real)
        if q == 0:
            reals[0] = arb(0)   # F = 0 exactly: every density carries m = k cos θ
        return tuple(reals)


def friction_balls(k: object, dps: int, pressure: str = "hertz") -> tuple:
    """(F, M, M_h) at k as Arb balls, each of relative radius ≤ 10^−(dps−3) (M_h is None at k = ∞).

    ``k`` as :func:`.law.force` takes it (already checked); raises :class:`QuadratureError` when a
    ball is wider than that."""
    out = _friction_balls(k, dps, pressure)
    limit = arb(10) ** (3 - dps)
    for name, v in zip(("F", "M", "M_h"), out):
        if v is None or v.is_zero():
            continue
        if not v.rad() <= limit * abs(v).lower():
            raise QuadratureError(f"the ball of {name} at k = {k!r}, {v.str(10)}, is wider than 10^-{dps - 3} relative")
    return out
