"""First-principles reference values in mpmath, at any precision.

Nothing here comes from the derivation: this module imports no SymPy and no other module of
the package.  It integrates the *model* numerically — the Hertz pressure times Coulomb's
elementary force, summed over the contact disk by 2-D tanh-sinh quadrature — so agreement
with the closed forms of :mod:`contensou_sym.contact` is evidence, not a formula checked
against itself.

Precision is only ever set locally (``mp.workdps``); every public function takes ``dps``
(an integer ≥ 15) and returns mpmath numbers rounded to that many digits.  Bad input raises
``ValueError`` naming the argument; a quadrature that does not converge raises
:class:`QuadratureError` rather than return a poor value.
"""

from __future__ import annotations

import numbers
from functools import lru_cache

from mpmath import mp, mpf
from mpmath.calculus.quadrature import TanhSinh

__all__ = [
    "QuadratureError",
    "force",
    "transverse_force",
    "moment",
    "moment_about_ic",
    "normal_load",
]

# =================================================================== friction law (issue 2) =====
#
# The model (section 1 of the paper), in units of the contact radius ε and of N f:
#
#   * the contact is the unit disk centred at C; the Hertz pressure is
#         σ(ρ) = (3 / 2π) · sqrt(1 − ρ²),    ρ = |P − C|,    so that ∬ σ dA = 1 (= N);
#   * the slip is a rotation with unit angular velocity ω ẑ about the instantaneous centre I,
#     at distance k from C; the slip velocity of a point P is ẑ × (P − I);
#   * Coulomb: the elementary force is dF = −σ · (slip velocity)/|slip velocity| · dA.
#
# Place I at the origin and C at (k, 0), so C slips along +y.  Then, per unit area,
#
#   F   = ∬ −dF·ŷ                  component opposite to the slip of C        eq. (1.1)
#   T   = ∬  dF·x̂                  component along IC (zero by symmetry)
#   M_h = ∬ −[(P − I) × dF]·ẑ     moment about I, positive opposing the spin
#   M   = ∬ −[(P − C) × dF]·ẑ     moment about C, positive opposing the spin  eq. (1.5)
#
# Coordinates: lines through I.  The line at angle θ meets the disk in the chord
#     r ∈ [m − a, m + a],   m = k cos θ,   a = sqrt(1 − k² sin²θ),
# where r is the signed distance from I along e_θ = (cos θ, sin θ) (the line is at distance
# k|sin θ| from C, hence the half-chord a).  P = I + r e_θ with r = m + a t, t ∈ [−1, 1], and
#     1 − ρ² = 1 − k² sin²θ − (a t)² = a² (1 − t²)       (Pythagoras),
# so σ = (3/2π) a sqrt(1 − t²): the square-root edges of the pressure are the ends t = ±1.
# The slip direction at P is sign(r) (−sin θ, cos θ) and the area element is |r| dr dθ, so
# the four integrands per unit dr dθ are, with the signs of r cancelling,
#     F: σ r cos θ,   T: σ r sin θ,   M_h: σ r²,   M: σ r (r − m) = σ r a t
# ((P − C)·(P − I) = r (r − m) is the lever of the force about C).  All four are smooth in
# r, also through I (r = 0), which is where the slip direction itself jumps.
#
# Ranges: for k ≤ 1 (I inside the disk or on its edge) every line through I is a chord and
# θ ∈ [0, π] covers the disk once; for k > 1 only |θ| ≤ θ* = asin(1/k) meets it.  The θ-range
# is split at π/2 (k ≤ 1) or at 0 (k > 1): the points where a(θ) is singular or nearly so
# (a = |cos θ| at k = 1, a ~ sqrt(θ* − θ) at θ*) are endpoints, which tanh-sinh tolerates.
# At k = 1 the point I is the end of every chord, at k = 0 their midpoint.
#
# k = ∞ (ω = 0, pure sliding) has limits: F = 1 (= ∬ σ dA, integrated), T = M = 0, M_h = +∞.
#
# Cost: one 2-D quadrature gives all four quantities (~0.8 s per k at dps = 50 on one core,
# growing roughly like dps²), cached per (k, dps).

_TANH_SINH = TanhSinh(mp)  # mpmath's tanh-sinh rule (nodes and weights, cached per precision)
_GUARD = 10  # extra working digits beyond the requested dps


class QuadratureError(ArithmeticError):
    """The tanh-sinh sums did not converge to the working precision within the degree cap."""


def _check_dps(dps: object) -> int:
    if isinstance(dps, bool) or not isinstance(dps, int):
        raise ValueError(f"dps must be an integer (decimal digits), got {dps!r}")
    if dps < 15:
        raise ValueError(f"dps must be >= 15 (below double precision there is no point), got {dps}")
    return dps


def _parse_k(k: object) -> object:
    """Validate k (a real number, a decimal string or an mpf; k ≥ 0, +inf allowed); return it."""
    if isinstance(k, bool) or not isinstance(k, (numbers.Real, str, mpf)):
        raise ValueError(f"k must be a real number (int, float, str or mpf), got {type(k).__name__} {k!r}")
    with mp.workdps(20):
        try:
            value = mp.mpf(k)
        except (ValueError, TypeError):
            raise ValueError(f"k must be a real number, got the string {k!r}") from None
        if mp.isnan(value):
            raise ValueError("k must not be NaN")
        if value < 0:
            raise ValueError(f"k must be >= 0 (the distance of the instantaneous centre), got {k!r}")
    return k


def _converged(history: list, scale) -> bool:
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


def _tanh_sinh(step_sum, n: int, what: str, absolute: tuple = ()) -> list:
    """∫_{−1}^{1} of n integrands at once, by mpmath's tanh-sinh rule, sharing the nodes.

    ``step_sum(degree)`` returns [Σ w f_i(x)] over the nodes that level ``degree`` adds
    (half of the nodes of a level are those of the previous one, as in ``mp.quad``).
    Levels are added until every component has converged to the working precision relative
    to its own size — or, for the indices in ``absolute`` (integrals that vanish), relative
    to the largest component.  Raises :class:`QuadratureError` at the degree cap instead of
    returning a poor value.
    """
    max_degree = _TANH_SINH.guess_degree(mp.prec) + 2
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
            if all(_converged([hh[i] for hh in history], largest if i in absolute else abs(level[i]))
                   for i in range(n)):
                return level
    raise QuadratureError(f"{what}: tanh-sinh did not reach {mp.dps} digits by degree {max_degree}")


def _nodes(degree: int) -> list:
    """The (x, w) nodes that tanh-sinh level ``degree`` adds on [−1, 1], at the working precision."""
    return _TANH_SINH.get_nodes(-1, 1, degree, mp.prec)


@lru_cache(maxsize=64)
def _chord_nodes(degree: int, prec: int, bits: int) -> tuple:
    """Level ``degree``'s nodes as integers (t·2^bits, w·sqrt(1 − t²)·2^bits).

    The weight carries the Hertz edge factor sqrt(1 − t²), which does not depend on the line.
    """
    with mp.workprec(bits + 10):
        return tuple((int(mp.nint(mp.ldexp(t, bits))), int(mp.nint(mp.ldexp(w * mp.sqrt(1 - t * t), bits))))
                     for t, w in _TANH_SINH.get_nodes(-1, 1, degree, prec))


def _chord_integrals(m, a, bits: int) -> list:
    """∫_{−1}^{1} sqrt(1 − t²) · [r, r², r t] dt with r = m + a t (the chord of one line).

    σ = (3/2π) a sqrt(1 − t²) and dr = a dt are multiplied in by the caller.  The step sums
    run in integers: with the nodes, m and a rounded to ``bits`` fraction bits every product
    and sum is exact.  That is the fastest arithmetic pure Python has, and it makes the large
    cancellations of the model exact: the parts of r = m + a t odd in t cancel between the
    nodes ±t, to the last bit, whether m ≪ a (k small) or m ≫ a (k large).
    """
    m_fx = int(mp.nint(mp.ldexp(m, bits))) << bits  # m · 2^(2 bits)
    a_fx = int(mp.nint(mp.ldexp(a, bits)))

    def step_sum(degree: int) -> list:
        s1 = s2 = s3 = 0
        for t, u in _chord_nodes(degree, mp.prec, bits):
            r = m_fx + a_fx * t  # r · 2^(2 bits)
            ur = u * r  # 2^(3 bits)
            s1 += ur
            s2 += ur * r  # 2^(5 bits)
            s3 += ur * t  # 2^(4 bits)
        return [mp.ldexp(mp.mpf(s1), -3 * bits), mp.ldexp(mp.mpf(s2), -5 * bits),
                mp.ldexp(mp.mpf(s3), -4 * bits)]

    return _tanh_sinh(step_sum, 3, "chord integral")


def _line_integrands(k, theta, bits: int) -> list:
    """[F, T, M, M_h] integrated along the chord of the line through I at angle θ (per dθ)."""
    c, s = mp.cos(theta), mp.sin(theta)
    a2 = 1 - (k * s) ** 2
    if a2 <= 0:  # the line misses the disk (only at θ = ±θ* up to rounding)
        return [mp.zero] * 4
    a = mp.sqrt(a2)
    p1, p2, p3 = _chord_integrals(k * c, a, bits)
    w = 3 / (2 * mp.pi) * a2  # σ's amplitude (3/2π) a times the Jacobian dr = a dt
    return [w * c * p1, w * s * p1, w * a * p3, w * p2]


def _theta_integral(k, lo, hi, bits: int) -> list:
    """[F, T, M, M_h] contributed by the lines θ ∈ [lo, hi] (tanh-sinh in θ, chords inside)."""
    half, mid = (hi - lo) / 2, (hi + lo) / 2

    def step_sum(degree: int) -> list:
        sums = [mp.zero] * 4
        for x, w in _nodes(degree):
            for i, v in enumerate(_line_integrands(k, mid + half * x, bits)):
                sums[i] += w * v
        return sums

    what = f"θ-integral on [{mp.nstr(lo, 5)}, {mp.nstr(hi, 5)}]"
    return [half * v for v in _tanh_sinh(step_sum, 4, what, absolute=(1,))]


@lru_cache(maxsize=256)
def _friction_law(k: object, dps: int) -> tuple:
    """(F, T, M, M_h) at k, rounded to ``dps`` digits; one 2-D quadrature shared by all four."""
    with mp.workdps(dps + _GUARD):
        kk = mp.mpf(k)
        if mp.isinf(kk):
            # Pure translation (ω = 0): every element slips along +y, so F = ∬ σ dA; the moment
            # about C and the transverse force vanish by the symmetry x ↦ −x of the disk; the
            # moment about the (infinitely distant) I is infinite.
            values = (_normal_load(), mp.zero, mp.zero, mp.inf)
        else:
            # F ~ (3π/8) k for small k: the chord sums then need log2(1/k) more fraction bits
            bits = mp.prec + 20 + (max(0, -mp.mag(kk)) if kk else 0)
            if kk <= 1:
                cuts = [mp.zero, mp.pi / 2, mp.pi]
            else:
                theta_star = mp.asin(1 / kk)
                cuts = [-theta_star, mp.zero, theta_star]
            total = [mp.zero] * 4
            for lo, hi in zip(cuts, cuts[1:]):
                total = [t + v for t, v in zip(total, _theta_integral(kk, lo, hi, bits))]
            values = tuple(total)
    with mp.workdps(dps):
        return tuple(+v for v in values)


def _normal_load():
    """∬ σ dA over the unit disk in polar coordinates (ρ, φ) about C, at the working precision."""

    def radial(degree: int) -> list:  # ∫_0^1 σ(ρ) ρ dρ with ρ = (1 + x)/2
        total = mp.zero
        for x, w in _nodes(degree):
            rho = (1 + x) / 2
            total += w * 3 / (2 * mp.pi) * mp.sqrt(1 - rho * rho) * rho
        return [total / 2]

    ring = _tanh_sinh(radial, 1, "radial integral")[0]

    def angular(degree: int) -> list:  # ∫_0^2π ring dφ with φ = π (1 + x): no φ-dependence
        return [mp.fsum(w * ring for _x, w in _nodes(degree)) * mp.pi]

    return _tanh_sinh(angular, 1, "angular integral")[0]


def normal_load(dps: int = 50) -> mpf:
    """∬ σ dA over the contact disk in units of N: equals 1 if the Hertz pressure is normalised.

    σ(ρ) = (3N / 2πε²) sqrt(1 − ρ²/ε²) (section 1), integrated numerically in polar
    coordinates about the contact centre.
    """
    dps = _check_dps(dps)
    with mp.workdps(dps + _GUARD):
        value = _normal_load()
    with mp.workdps(dps):
        return +value


def force(k: object, dps: int = 50) -> mpf:
    """F / (N f): the friction force opposite to the slip of the contact centre, eq. (1.1)/(1.3).

    F = ∬ σ cos θ dA (the elementary forces projected on the slip of C), by 2-D quadrature.
    k = h/ε ≥ 0; k = inf (pure sliding) gives 1.
    """
    return _friction_law(_parse_k(k), _check_dps(dps))[0]


def transverse_force(k: object, dps: int = 50) -> mpf:
    """The force component along the line IC, per N f: zero by symmetry (text after eq. 1.1).

    Integrated numerically over the whole disk, so its size measures the quadrature's noise.
    """
    return _friction_law(_parse_k(k), _check_dps(dps))[1]


def moment(k: object, dps: int = 50) -> mpf:
    """M / (N f ε): the friction moment about the contact centre C, eq. (1.5).

    Positive when it opposes the spin.  M = ∬ σ (P − C)·(P − I)/|P − I| dA.
    k = inf (pure sliding) gives 0.
    """
    return _friction_law(_parse_k(k), _check_dps(dps))[2]


def moment_about_ic(k: object, dps: int = 50) -> mpf:
    """M_h / (N f ε): the friction moment about the instantaneous centre I (the M_h integrals).

    M_h = ∬ σ |P − I| dA, positive when it opposes the spin.  k = inf gives +inf.
    """
    return _friction_law(_parse_k(k), _check_dps(dps))[3]


# =================================================================== rolling sphere (issue 5) =====
