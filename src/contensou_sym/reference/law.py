"""The friction law from first principles: F, T, M, M_h of a Coulomb contact by 2-D tanh-sinh quadrature.

The model and its coordinates are in the notes below; ``ball=True`` hands the same quantities to
:mod:`.balls` (enclosures by Arb).
"""

# =================================================================== friction law ==================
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
# Uniform pressure (``pressure="uniform"``, a flat punch): σ = 1/π on the unit disk, so σ has no
# edge factor: σ dr = (a/π) dt on the chord, whose integrands r, r², r t are then polynomials of
# degree ≤ 2 in t, integrated exactly by the 2-point Gauss–Legendre rule (nodes ±1/√3, computed
# by the Newton iteration of the sphere's collocation below).  The θ-densities then carry odd powers
# of a(θ): at k = 1 ± δ they are nearly singular at the cut θ = π/2 (k < 1) or at θ* (k > 1),
# endpoints of the tanh-sinh rule.
#
# Cost: one 2-D quadrature gives all four quantities (~0.8 s per k at dps = 50 on one core,
# growing roughly like dps²), cached per (k, dps).


from __future__ import annotations

from functools import lru_cache

from mpmath import mp, mpf
from mpmath.libmp import dps_to_prec

from .gauss_legendre import gauss_legendre
from .inputs import check_dps, check_pressure, parse_k, show
from .tanh_sinh import TANH_SINH, integrate, nodes

__all__ = ["force", "transverse_force", "moment", "moment_about_ic", "normal_load", "clear_cache"]

_GUARD = 10  # extra working digits beyond the requested dps



@lru_cache(maxsize=64)
def _chord_nodes(degree: int, prec: int, bits: int) -> tuple:
    """Level ``degree``'s nodes as integers (t·2^bits, w·sqrt(1 − t²)·2^bits).

    The weight carries the Hertz edge factor sqrt(1 − t²), which does not depend on the line.
    """
    with mp.workprec(bits + 10):
        return tuple((int(mp.nint(mp.ldexp(t, bits))), int(mp.nint(mp.ldexp(w * mp.sqrt(1 - t * t), bits))))
                     for t, w in TANH_SINH.get_nodes(-1, 1, degree, prec))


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

    return integrate(step_sum, 3, "chord integral")


def _uniform_chord_integrals(m, a) -> list:
    """∫_{−1}^{1} [r, r², r t] dt with r = m + a t, by the 2-point Gauss–Legendre rule (exact here)."""
    (x, w), = gauss_legendre(2, mp.prec)
    rp, rm = m + a * x, m - a * x
    return [w * (rp + rm), w * (rp * rp + rm * rm), w * x * (rp - rm)]


def _line_integrands(k, theta, bits: int, pressure: str = "hertz") -> list:
    """[F, T, M, M_h] integrated along the chord of the line through I at angle θ (per dθ)."""
    c, s = mp.cos(theta), mp.sin(theta)
    a2 = 1 - (k * s) ** 2
    if a2 <= 0:  # the line misses the disk (only at θ = ±θ* up to rounding)
        return [mp.zero] * 4
    a = mp.sqrt(a2)
    if pressure == "uniform":
        p1, p2, p3 = _uniform_chord_integrals(k * c, a)
        w = a / mp.pi  # σ = 1/π times the Jacobian dr = a dt
        return [w * c * p1, w * s * p1, w * a * p3, w * p2]
    p1, p2, p3 = _chord_integrals(k * c, a, bits)
    w = 3 / (2 * mp.pi) * a2  # σ's amplitude (3/2π) a times the Jacobian dr = a dt
    return [w * c * p1, w * s * p1, w * a * p3, w * p2]


def _theta_integral(k, lo, hi, bits: int, pressure: str = "hertz") -> list:
    """[F, T, M, M_h] contributed by the lines θ ∈ [lo, hi] (tanh-sinh in θ, chords inside)."""
    half, mid = (hi - lo) / 2, (hi + lo) / 2

    def step_sum(degree: int) -> list:
        sums = [mp.zero] * 4
        for x, w in nodes(degree):
            for i, v in enumerate(_line_integrands(k, mid + half * x, bits, pressure)):
                sums[i] += w * v
        return sums

    what = f"θ-integral on [{mp.nstr(lo, 5)}, {mp.nstr(hi, 5)}]"
    return [half * v for v in integrate(step_sum, 4, what, absolute=(1,))]


@lru_cache(maxsize=256)
def _friction_law(k: object, dps: int, pressure: str = "hertz") -> tuple:
    """(F, T, M, M_h) at k, rounded to ``dps`` digits; one 2-D quadrature shared by all four."""
    # the uniform chord sums cancel in floating point (r± = m ± a t, m ≪ a for small k; m ≫ a for
    # large k): log2 of the ratio in extra bits keeps the working precision on the result
    extra = 0
    if pressure == "uniform":
        with mp.workdps(20):
            kk = mp.mpf(k)
            extra = 0 if (kk == 0 or mp.isinf(kk)) else abs(int(mp.mag(kk))) + 8
    with mp.workprec(dps_to_prec(dps + _GUARD) + extra):
        kk = mp.mpf(k)
        if mp.isinf(kk):
            # Pure translation (ω = 0): every element slips along +y, so F = ∬ σ dA; the moment
            # about C and the transverse force vanish by the symmetry x ↦ −x of the disk; the
            # moment about the (infinitely distant) I is infinite.
            values = (_normal_load(pressure), mp.zero, mp.zero, mp.inf)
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
                total = [t + v for t, v in zip(total, _theta_integral(kk, lo, hi, bits, pressure))]
            values = tuple(total)
    with mp.workdps(dps):
        return tuple(+v for v in values)


def _pressure(rho, pressure: str):
    """σ(ρ) in units of N/ε²: (3/2π) sqrt(1 − ρ²) (Hertz) or 1/π (uniform), for ρ ≤ 1."""
    return 3 / (2 * mp.pi) * mp.sqrt(1 - rho * rho) if pressure == "hertz" else 1 / mp.pi


def _normal_load(pressure: str = "hertz"):
    """∬ σ dA over the unit disk in polar coordinates (ρ, φ) about C, at the working precision."""

    def radial(degree: int) -> list:  # ∫_0^1 σ(ρ) ρ dρ with ρ = (1 + x)/2
        total = mp.zero
        for x, w in nodes(degree):
            rho = (1 + x) / 2
            total += w * _pressure(rho, pressure) * rho
        return [total / 2]

    ring = integrate(radial, 1, "radial integral")[0]

    def angular(degree: int) -> list:  # ∫_0^2π ring dφ with φ = π (1 + x): no φ-dependence
        return [mp.fsum(w * ring for _x, w in nodes(degree)) * mp.pi]

    return integrate(angular, 1, "angular integral")[0]


def normal_load(dps: int = 50, pressure: str = "hertz") -> mpf:
    """∬ σ dA over the contact disk in units of N: equals 1 if the Hertz pressure is normalised.

    σ(ρ) = (3N / 2πε²) sqrt(1 − ρ²/ε²) (section 1), integrated numerically in polar
    coordinates about the contact centre.

    >>> print(normal_load(20), normal_load(20, pressure="uniform"))
    1.0 1.0
    >>> normal_load(10)
    Traceback (most recent call last):
        ...
    ValueError: dps must be >= 15 (below double precision there is no point), got 10
    """
    dps, pressure = check_dps(dps), check_pressure(pressure)
    with mp.workdps(dps + _GUARD):
        value = _normal_load(pressure)
    with mp.workdps(dps):
        return +value


def _ball(k: object, dps: int, pressure: str, index: int, name: str):
    """The ``index``-th of (F, M, M_h) as an Arb ball (:mod:`.balls`), arguments checked."""
    from .balls import friction_balls

    k, dps, pressure = parse_k(k), check_dps(dps), check_pressure(pressure)
    value = friction_balls(k, dps, pressure)[index]
    if value is None:
        raise ValueError(f"{name} is infinite at k = inf: there is no ball to return")
    return value


def _flag(ball: object) -> bool:
    if not isinstance(ball, bool):
        raise ValueError(f"ball must be True or False, got {show(ball)}")
    return ball


def force(k: object, dps: int = 50, pressure: str = "hertz", ball: bool = False):
    """F / (N f): the friction force opposite to the slip of the contact centre, eq. (1.1)/(1.3).

    F = ∬ σ cos θ dA (the elementary forces projected on the slip of C), by 2-D quadrature.
    k = h/ε ≥ 0; k = inf (pure sliding) gives 1.  ``pressure`` is "hertz" (the paper's) or
    "uniform" (σ = N/(πε²)); the same for :func:`moment`, :func:`moment_about_ic`,
    :func:`transverse_force` and :func:`normal_load`.  ``ball=True``: an Arb ball (``flint.arb``)
    that provably contains F, of relative radius ≤ 10^−(dps−3), from the θ-quadrature of the chord
    moments in Arb (:mod:`.balls`); the same for :func:`moment` and :func:`moment_about_ic`.

    At k = 1, F = 9π/32 (the k ≤ 1 closed form (3π/8) k − (3π/32) k³ of (1.3)); pure sliding
    gives F = 1:

    >>> print(mp.nstr(force(1, dps=20) / mp.pi, 20), force("inf", dps=20))
    0.28125 1.0
    >>> from flint import arb
    >>> F = force(1, dps=20, ball=True)
    >>> print(F.str(15, radius=False), F.overlaps(9 * arb.pi() / 32))
    0.883572933822129 True
    >>> force(-1)
    Traceback (most recent call last):
        ...
    ValueError: k must be >= 0 (the distance of the instantaneous centre), got -1
    """
    if _flag(ball):
        return _ball(k, dps, pressure, 0, "F")
    return _friction_law(parse_k(k), check_dps(dps), check_pressure(pressure))[0]


def clear_cache() -> None:
    """Forget the quadratures kept for F, T, M and M_h (one is shared by the four at each k), so
    that the next call computes its own: for timing the reference cold.

    >>> _ = force("0.5", dps=20)
    >>> clear_cache()
    >>> _friction_law.cache_info().currsize
    0
    """
    _friction_law.cache_clear()


def transverse_force(k: object, dps: int = 50, pressure: str = "hertz") -> mpf:
    """The force component along the line IC, per N f: zero by symmetry (text after eq. 1.1).

    Integrated numerically over the whole disk, so its size measures the quadrature's noise.

    >>> abs(transverse_force(0.5, dps=20)) < mp.mpf(10) ** -20
    True
    """
    return _friction_law(parse_k(k), check_dps(dps), check_pressure(pressure))[1]


def moment(k: object, dps: int = 50, pressure: str = "hertz", ball: bool = False):
    """M / (N f ε): the friction moment about the contact centre C, eq. (1.5).

    Positive when it opposes the spin.  M = ∬ σ (P − C)·(P − I)/|P − I| dA.
    k = inf (pure sliding) gives 0.  ``ball`` as in :func:`force`.

    The k ≤ 1 closed form of (1.5) is (3π/16)(1 − k² + (3/8) k⁴): 3π/16 at k = 0, 9π/128 at
    k = 1; under the uniform pressure M(0) = ∬ ρ dA/π = 2/3:

    >>> print(mp.nstr(moment(0, dps=20) / mp.pi, 20), mp.nstr(moment(1, dps=20) / mp.pi, 20))
    0.1875 0.0703125
    >>> print(moment(0, dps=20, pressure="uniform"), moment("inf", dps=20))
    0.666666666666667 0.0
    """
    if _flag(ball):
        return _ball(k, dps, pressure, 1, "M")
    return _friction_law(parse_k(k), check_dps(dps), check_pressure(pressure))[2]


def moment_about_ic(k: object, dps: int = 50, pressure: str = "hertz", ball: bool = False):
    """M_h / (N f ε): the friction moment about the instantaneous centre I (the M_h integrals).

    M_h = ∬ σ |P − I| dA, positive when it opposes the spin.  k = inf gives +inf (with
    ``ball=True``: ValueError, an infinite value has no ball).  ``ball`` as in :func:`force`.

    For k ≤ 1, M_h = M + (3/4) k² (π/2 − (π/8) k²): 45π/128 at k = 1.

    >>> print(mp.nstr(moment_about_ic(1, dps=20) / mp.pi, 20), moment_about_ic("inf", dps=20))
    0.3515625 +inf
    >>> moment_about_ic("inf", dps=20, ball=True)
    Traceback (most recent call last):
        ...
    ValueError: M_h is infinite at k = inf: there is no ball to return
    """

    if _flag(ball):
        return _ball(k, dps, pressure, 2, "M_h")
    return _friction_law(parse_k(k), check_dps(dps), check_pressure(pressure))[3]
