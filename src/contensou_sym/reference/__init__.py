"""First-principles reference values in mpmath, at any precision.

Nothing here comes from the derivation: this module imports no SymPy and no other module of
the package.  It integrates the *model* numerically — the Hertz (or, with ``pressure="uniform"``,
the uniform) pressure times Coulomb's
elementary force, summed over the contact disk by 2-D tanh-sinh quadrature — so agreement
with the closed forms of :mod:`contensou_sym.contact` is evidence, not a formula checked
against itself.

The rolling sphere of section 2 (:func:`stop_time`, :func:`trajectory`) is integrated under the
exact law with F and M from the same model (a 1-D θ-quadrature of the chord moments, checked
against the 2-D one), or under the Padé fits (1.4)/(1.6) with ``law="pade"``; under the fits
also its slip distance ∫ v dτ (:func:`slip_distance`).

Precision is only ever set locally (``mp.workdps``); every public function takes ``dps``
(an integer ≥ 15) and returns mpmath numbers rounded to that many digits.  Bad input raises
``ValueError`` naming the argument; a quadrature that does not converge raises
:class:`QuadratureError` rather than return a poor value.
"""

from __future__ import annotations

import math
import numbers
from functools import lru_cache

from mpmath import mp, mpf
from mpmath.calculus.quadrature import TanhSinh
from mpmath.libmp import dps_to_prec, from_man_exp, to_fixed

__all__ = [
    "QuadratureError",
    "force",
    "transverse_force",
    "moment",
    "moment_about_ic",
    "normal_load",
]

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

PRESSURES = ("hertz", "uniform")
_TANH_SINH = TanhSinh(mp)  # mpmath's tanh-sinh rule (nodes and weights, cached per precision)
_GUARD = 10  # extra working digits beyond the requested dps


class QuadratureError(ArithmeticError):
    """The tanh-sinh sums did not converge to the working precision within the degree cap."""


def _scalar(value: object) -> object:
    """A 0-d array as the Python scalar it holds, NumPy scalars as Python int/float (exactly).

    mpmath takes neither a NumPy float32 nor a 0-d array; ``bool`` (and NumPy bools) stay as they
    are, to be refused by the callers.
    """
    if getattr(value, "shape", None) == () and callable(getattr(value, "item", None)):
        value = value.item()
    if type(value).__module__ == "numpy" and not isinstance(value, (bool, mpf)):
        if isinstance(value, numbers.Integral):
            return int(value)
        if isinstance(value, numbers.Real):
            return float(value)
    return value


def _show(value: object) -> str:
    """``value`` for a message: plain numbers (``-1.0``, not ``np.float64(-1.0)``)."""
    value = _scalar(value)
    return f"{type(value).__name__} {value!r}" if not isinstance(value, (numbers.Real, str, mpf)) else repr(value)


def _check_pressure(pressure: object) -> str:
    if not isinstance(pressure, str) or pressure not in PRESSURES:
        raise ValueError(f"pressure must be one of {', '.join(map(repr, PRESSURES))}, got {_show(pressure)}")
    return pressure


def _check_dps(dps: object) -> int:
    value = _scalar(dps)
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"dps must be an integer (decimal digits), got {_show(dps)}")
    value = int(value)
    if value < 15:
        raise ValueError(f"dps must be >= 15 (below double precision there is no point), got {value}")
    return value


def _parse_k(k: object) -> object:
    """Validate k (a real number, a decimal string or an mpf; k ≥ 0, +inf allowed); return it
    (NumPy scalars and 0-d arrays as the Python number they hold)."""
    k = _scalar(k)
    if isinstance(k, bool) or not isinstance(k, (numbers.Real, str, mpf)):
        raise ValueError(f"k must be a real number (int, float, str or mpf), got {_show(k)}")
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


def _uniform_chord_integrals(m, a) -> list:
    """∫_{−1}^{1} [r, r², r t] dt with r = m + a t, by the 2-point Gauss–Legendre rule (exact here)."""
    (x, w), = _gauss_legendre(2, mp.prec)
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
        for x, w in _nodes(degree):
            for i, v in enumerate(_line_integrands(k, mid + half * x, bits, pressure)):
                sums[i] += w * v
        return sums

    what = f"θ-integral on [{mp.nstr(lo, 5)}, {mp.nstr(hi, 5)}]"
    return [half * v for v in _tanh_sinh(step_sum, 4, what, absolute=(1,))]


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
        for x, w in _nodes(degree):
            rho = (1 + x) / 2
            total += w * _pressure(rho, pressure) * rho
        return [total / 2]

    ring = _tanh_sinh(radial, 1, "radial integral")[0]

    def angular(degree: int) -> list:  # ∫_0^2π ring dφ with φ = π (1 + x): no φ-dependence
        return [mp.fsum(w * ring for _x, w in _nodes(degree)) * mp.pi]

    return _tanh_sinh(angular, 1, "angular integral")[0]


def normal_load(dps: int = 50, pressure: str = "hertz") -> mpf:
    """∬ σ dA over the contact disk in units of N: equals 1 if the Hertz pressure is normalised.

    σ(ρ) = (3N / 2πε²) sqrt(1 − ρ²/ε²) (section 1), integrated numerically in polar
    coordinates about the contact centre.
    """
    dps, pressure = _check_dps(dps), _check_pressure(pressure)
    with mp.workdps(dps + _GUARD):
        value = _normal_load(pressure)
    with mp.workdps(dps):
        return +value


def force(k: object, dps: int = 50, pressure: str = "hertz") -> mpf:
    """F / (N f): the friction force opposite to the slip of the contact centre, eq. (1.1)/(1.3).

    F = ∬ σ cos θ dA (the elementary forces projected on the slip of C), by 2-D quadrature.
    k = h/ε ≥ 0; k = inf (pure sliding) gives 1.  ``pressure`` is "hertz" (the paper's) or
    "uniform" (σ = N/(πε²)); the same for :func:`moment`, :func:`moment_about_ic`,
    :func:`transverse_force` and :func:`normal_load`.
    """
    return _friction_law(_parse_k(k), _check_dps(dps), _check_pressure(pressure))[0]


def transverse_force(k: object, dps: int = 50, pressure: str = "hertz") -> mpf:
    """The force component along the line IC, per N f: zero by symmetry (text after eq. 1.1).

    Integrated numerically over the whole disk, so its size measures the quadrature's noise.
    """
    return _friction_law(_parse_k(k), _check_dps(dps), _check_pressure(pressure))[1]


def moment(k: object, dps: int = 50, pressure: str = "hertz") -> mpf:
    """M / (N f ε): the friction moment about the contact centre C, eq. (1.5).

    Positive when it opposes the spin.  M = ∬ σ (P − C)·(P − I)/|P − I| dA.
    k = inf (pure sliding) gives 0.
    """
    return _friction_law(_parse_k(k), _check_dps(dps), _check_pressure(pressure))[2]


def moment_about_ic(k: object, dps: int = 50, pressure: str = "hertz") -> mpf:
    """M_h / (N f ε): the friction moment about the instantaneous centre I (the M_h integrals).

    M_h = ∬ σ |P − I| dA, positive when it opposes the spin.  k = inf gives +inf.
    """
    return _friction_law(_parse_k(k), _check_dps(dps), _check_pressure(pressure))[3]


# =================================================================== rolling sphere =================
#
# The model is the system (2.6) itself, for u = Rω_z ≥ 0 and the slip speed v ≥ 0:
#
#     du/dτ = −5μ²u/(16μu + 15πv),      dv/dτ = −7v/(8μu + 3πv).
#
# Nothing of the closed-form solution (orbits, ₂F₁) is used.  The only fact used is that the
# right-hand sides are homogeneous of degree 0, read off from the formulas above: with
# y = ln(v/u) and L = ln u as functions of w = y_0 − y (w grows as the motion proceeds),
#
#     dL/dw = −φ_u/(φ_v − φ_u),      dτ/dw = −e^L/(φ_v − φ_u),
#     φ_u = (du/dτ)/u and φ_v = (dv/dτ)/v at (u, v) = (1, e^y)   (both scale like 1/u),
#
# a smooth, non-stiff system whose right-hand side is singular only at complex w (q = e^y on the
# negative real axis, |Im w| = π).  It is integrated by a high-order Taylor method: q(w) = q_c e^(−h)
# has known Taylor coefficients, and truncated power-series arithmetic (reciprocal, product,
# exponential) gives those of L and τ, so each step of length h = 1/2 ≤ π/6 is exact to the
# working precision with ~(dps + 15)/0.8 terms.  The end of slip, y → −∞ (u, v → 0 together at τ*),
# is an infinitely long tail in w; below q_t = μ/50 (a quarter of the radius of convergence
# in q, whose nearest singularity is at |q| ≈ 0.25μ…0.34μ) the same rates are expanded in powers of q,
#     dL/dq = α(q)/q,  α = −A,   dτ/dq = −e^L B(q)/q,
# and integrated term by term: e^L = C q^(α_0) G(q), τ_rem(q) = C Σ_k (G·B)_k q^(k+α_0)/(k+α_0).
# The slip distance S = ∫ v dτ rides along: dS/dw = v dτ/dw = q e^(2L) B in the steps, and in the
# tail dS/dq = −e^(2L) B(q), so the distance left S_rem(q) = C² Σ_k (G²·B)_k q^(k+2α_0+1)/(k+2α_0+1).
# On the axes the motion is elementary: u ≡ 0, v = v_0 − 7τ/(3π); v ≡ 0, u = u_0 − 5μτ/16.

_SPHERE_GUARD = 12
_TAYLOR_STEP = mpf(1) / 2


def _parse_nonneg(name: str, value: object, positive: bool = False) -> mpf:
    """``value`` as an mpf at the working precision (call it inside ``mp.workdps``).

    Floats and ints are taken exactly (a binary64 value has 53 bits, the working precision more);
    a decimal string is rounded once, to the working precision, so "0.1" is one tenth to all the
    working digits and not the binary64 neighbour of 0.1; an mpf is rounded to the working
    precision; a Fraction is divided at it.  NumPy scalars and 0-d arrays are taken as the Python
    numbers they hold.
    """
    value = _scalar(value)
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, str, mpf)):
        raise ValueError(f"{name} must be a real number, got {_show(value)}")
    try:
        if isinstance(value, numbers.Rational) and not isinstance(value, numbers.Integral):
            x = mp.mpf(value.numerator) / value.denominator
        else:
            x = mp.mpf(value)
    except (ValueError, TypeError):
        raise ValueError(f"{name} must be a real number, got {type(value).__name__} {value!r}") from None
    if mp.isnan(x) or mp.isinf(x):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if x < 0 or (positive and x == 0):
        raise ValueError(f"{name} must be {'positive' if positive else '>= 0'}, got {value!r}")
    return x


def _check_law(law: object) -> str:
    if not isinstance(law, str) or law not in ("exact", "pade"):
        raise ValueError(f"law must be 'exact' (eqs. (1.3), (1.5)) or 'pade' (the fits (1.4), (1.6)), "
                         f"got {law!r}")
    return law


def _sphere_values(mu, u0, v0) -> list:
    """mu, u0, v0 parsed at the working precision (call inside ``mp.workdps``)."""
    out = [_parse_nonneg("mu", mu, positive=True), _parse_nonneg("u0", u0), _parse_nonneg("v0", v0)]
    if out[0] > 1:
        raise ValueError(f"mu must be at most 1 (μ = ε/R), got {_show(mu)}")
    return out


# --- truncated power series (lists of coefficients, n terms) ---

def _s_mul(a: list, b: list) -> list:
    return [mp.fsum(a[j] * b[k - j] for j in range(k + 1)) for k in range(len(a))]


def _s_recip(d: list) -> list:
    r = [1 / d[0]]
    for k in range(1, len(d)):
        r.append(-mp.fsum(d[j] * r[k - j] for j in range(1, k + 1)) * r[0])
    return r


def _s_exp(L: list, value0) -> list:
    """Series of e^L given e^(L_0) = value0 (L[0] is not used)."""
    E = [value0]
    for k in range(1, len(L)):
        E.append(mp.fsum(j * L[j] * E[k - j] for j in range(1, k + 1)) / k)
    return E


def _s_integrate(a: list, c0) -> list:
    return [c0] + [a[k] / (k + 1) for k in range(len(a) - 1)]


def _rates_series(mu, qser: list) -> tuple:
    """Series of A = dL/dw and B = e^(−L) dτ/dw when q has the series ``qser``."""
    d1 = [15 * mp.pi * c for c in qser]
    d1[0] += 16 * mu
    d2 = [3 * mp.pi * c for c in qser]
    d2[0] += 8 * mu
    phi_u = [-5 * mu**2 * c for c in _s_recip(d1)]   # (du/dτ)/u at u = 1
    phi_v = [-7 * c for c in _s_recip(d2)]           # (dv/dτ)/v at u = 1
    rden = _s_recip([pv - pu for pu, pv in zip(phi_u, phi_v)])
    A = [-c for c in _s_mul(phi_u, rden)]
    B = [-c for c in rden]
    return A, B


def _polyval(c: list, x):
    return mp.polyval(c[::-1], x)


class _SlipSolution:
    """The solution of (2.6) from (u_0, v_0) (u_0, v_0 > 0): Taylor steps in w, then the q-series tail."""

    def __init__(self, mu, u0, v0, dps):
        self.mu = mu
        n = int((dps + 5) / 0.79) + 4     # (h/π)^n ≤ 10^−(dps+5) for h = 1/2
        self.y0 = mp.log(v0 / u0)
        q_t = mu / 50
        self.steps = []                    # (w_start, h, L series, τ series, S series)
        w, L, T, S = mp.zero, mp.log(u0), mp.zero, mp.zero
        w_tail = max(self.y0 - mp.log(q_t), mp.zero)
        while w < w_tail:
            h = min(_TAYLOR_STEP, w_tail - w)
            q_c = mp.exp(self.y0 - w)
            qser = [q_c * (-1) ** k / mp.factorial(k) for k in range(n)]
            A, B = _rates_series(mu, qser)
            Ls = _s_integrate(A, L)
            Ts = _s_integrate(_s_mul(_s_exp(Ls, mp.exp(L)), B), T)
            Ss = _s_integrate(_s_mul(_s_mul(_s_exp([2 * c for c in Ls], mp.exp(2 * L)), qser), B), S)
            self.steps.append((w, h, Ls, Ts, Ss))
            w, L, T, S = w + h, _polyval(Ls, h), _polyval(Ts, h), _polyval(Ss, h)
        self.q_tail = mp.exp(self.y0 - w)
        self.T_tail, self.L_tail = T, L
        # tail: series in q about 0 (ratio q_t / radius ≤ 1/4: n_t terms)
        n_t = int((dps + 5) / 0.6) + 4
        A, B = _rates_series(mu, [mp.zero, mp.one] + [mp.zero] * (n_t - 2))
        self.alpha = [-c for c in A]       # dL/dq = α(q)/q
        logG = [mp.zero] + [self.alpha[k] / k for k in range(1, n_t)]
        G = _s_exp(logG, mp.one)
        self.GB = _s_mul(G, B)
        self.logG = logG
        a0 = self.alpha[0]
        qt = self.q_tail
        self.C = mp.exp(L) * qt ** (-a0) / mp.exp(_polyval(logG, qt))
        self.stop = T + self.tail_time(qt)
        self.GGB = _s_mul(G, self.GB)
        self.distance = S + self.tail_distance(qt)

    def tail_time(self, q):
        """Remaining time from the point q ≤ q_t of the orbit."""
        a0 = self.alpha[0]
        return self.C * mp.fsum(c * q ** (k + a0) / (k + a0) for k, c in enumerate(self.GB))

    def tail_distance(self, q):
        """Remaining slip distance ∫ v dτ from the point q ≤ q_t of the orbit."""
        p = 2 * self.alpha[0] + 1
        return self.C**2 * mp.fsum(c * q ** (k + p) / (k + p) for k, c in enumerate(self.GGB))

    def tail_L(self, q):
        return mp.log(self.C) + self.alpha[0] * mp.log(q) + _polyval(self.logG, q)

    def at_time(self, tau):
        """(u, v, S) at τ (0 ≤ τ < τ*), S = ∫_0^τ v dτ'."""
        if tau <= self.T_tail:
            for w0, h, Ls, Ts, Ss in self.steps:
                if _polyval(Ts, h) >= tau:
                    break
            dTs = [(k + 1) * Ts[k + 1] for k in range(len(Ts) - 1)]
            x = h * (tau - Ts[0]) / (_polyval(Ts, h) - Ts[0]) if _polyval(Ts, h) > Ts[0] else mp.zero
            for _ in range(100):
                dx = (_polyval(Ts, x) - tau) / _polyval(dTs, x)
                x -= dx
                if abs(dx) <= 16 * mp.eps * (1 + abs(tau) / abs(_polyval(dTs, x))):
                    break
            else:
                raise ArithmeticError("sphere_trajectory: Newton on a Taylor step did not converge")
            u = mp.exp(_polyval(Ls, x))
            return u, u * mp.exp(self.y0 - w0 - x), _polyval(Ss, x)
        rem = self.stop - tau
        a0 = self.alpha[0]
        lq = mp.log(rem * a0 / (self.C * self.GB[0])) / a0      # leading term of the tail
        lq = min(lq, mp.log(self.q_tail))
        for _ in range(200):
            q = mp.exp(lq)
            tr = self.tail_time(q)
            slope = mp.exp(self.tail_L(q)) * _polyval(self.GB, q) / mp.exp(_polyval(self.logG, q)) / tr
            dl = (mp.log(tr) - mp.log(rem)) / slope
            lq -= dl
            # converged to the working precision: the residual's rounding is eps·|ln rem|
            if abs(dl) <= 16 * mp.eps * (1 + abs(lq) + abs(mp.log(rem)) / slope):
                break
        else:
            raise ArithmeticError("sphere_trajectory: Newton in the tail did not converge")
        q = mp.exp(lq)
        u = mp.exp(self.tail_L(q))
        return u, q * u, self.distance - self.tail_distance(q)


@lru_cache(maxsize=256)
def _slip_solution(mu, u0, v0, dps):
    return _SlipSolution(mu, u0, v0, dps)


# ============================================================ rolling sphere, exact law =====
#
# The model.  In the time τ = (3πNf/(2m)) t, with u = R|ω_z| ≥ 0, the slip speed v ≥ 0 and
# μ = ε/R ∈ (0, 1], the slip phase of the sphere is (section 2: (2.5) with the friction force
# F̂ = Nf F(k) of eq. (1.1)/(1.3) and the friction moment M̂ = Nfε M(k) about the contact centre
# of eq. (1.5), k = h/ε = v/(ε|ω_z|) = v/(μu)):
#
#     du/dτ = −(5μ/(3π)) M(k),      dv/dτ = −(7/(3π)) F(k),      k = v/(μu).
#
# With the Padé fits F = 3πk/(8 + 3πk), M = 3π/(16 + 15πk) this is the system of the section
# above: −(5μ/3π)·3π/(16 + 15πv/(μu)) = −5μ²u/(16μu + 15πv) and −(7/3π)·3πk/(8 + 3πk) =
# −7v/(8μu + 3πv).  Here F and M are the model's own, evaluated as below (nothing is taken from
# the closed forms of the derivation).
#
# F and M by a 1-D quadrature.  In the coordinates of the friction-law section (lines through I
# at angle θ, chord r = m + a t, m = k cos θ, a = sqrt(1 − k² sin²θ), σ = (3/2π) a sqrt(1 − t²),
# dr = a dt) the per-line integrands are F: σ r cos θ and M: σ r a t per unit dr dθ.  Along a chord
# only t varies, and with the semicircle moments
#     ∫_{−1}^{1} sqrt(1 − t²) dt = π/2,   ∫ sqrt(1 − t²) t dt = 0,   ∫ sqrt(1 − t²) t² dt = π/8
# (t = sin φ: ∫ cos²φ dφ = π/2, ∫ sin²φ cos²φ dφ = π/8 over [−π/2, π/2]) they integrate to
#     F: (3/2π) a · a · cos θ · ∫ sqrt(1 − t²)(m + a t) dt = (3/2π) a² cos θ (π/2) m
#          = (3/4) k cos²θ (1 − k² sin²θ),
#     M: (3/2π) a · a · a · ∫ sqrt(1 − t²)(m + a t) t dt = (3/2π) a³ · a π/8
#          = (3/16) (1 − k² sin²θ)²,
# per unit θ (σ's amplitude (3/2π) a, the Jacobian dr = a dt, then the chord moment).  Both are
# trigonometric polynomials in θ; they are integrated numerically, by an n-point Gauss–Legendre
# rule, over θ ∈ [0, π] for k ≤ 1 and over θ = θ* x, x ∈ [−1, 1], θ* = asin(1/k), for k > 1
# (both densities are even in θ and even about π/2, so only the nodes x > 0 are evaluated).
#
# The rule's error is bounded a priori (Trefethen, SIAM Rev. 50 (2008), Thm 4.5): if g is analytic
# in the Bernstein ellipse E_ρ (foci ±1, semi-axes sum ρ) and |g| ≤ B there, the n-point rule errs
# by at most (64/15) B ρ^(−2n)/(ρ² − 1).  The densities are entire; on E_ρ, |Im x| ≤ b = (ρ − 1/ρ)/2
# and |Re x| ≤ A = (ρ + 1/ρ)/2, and with |cos θ|, |sin θ| ≤ cosh(Im θ):
#   * k ≤ 1, θ = (π/2)(1 + x): |Im θ| ≤ Y = (π/2) b, so with C = cosh Y
#       |g_F| ≤ k (π/2)(3/4) C² (1 + C²),   |g_M| ≤ (π/2)(3/16)(1 + C²)²;
#   * k > 1, g = θ*·density(θ* x): kθ* ≤ π/2 (asin y ≤ πy/2), |k sin(Re θ)| ≤ kθ*A ≤ πA/2 and
#     k sinh(θ* b) ≤ sinh((π/2) b) (sinh(tb)/t increases with t ≤ π/2), so k²|sin θ|² ≤ Q =
#     (πA/2)² + sinh²Y and
#       |g_F| ≤ (π/2)(3/4) C² (1 + Q),   |g_M| ≤ θ* (3/16)(1 + Q)².
# n is the smallest even number for which these bounds (minimised over ρ) are below the working
# precision relative to F and M; every evaluation checks its bound against the value it computed
# and raises QuadratureError rather than return a value the bound does not certify.  n ≈ 0.6 times
# the working digits (26 nodes, 13 evaluated, at dps = 30).  No cancellation: both sums have
# positive terms (1 − k² sin²θ ≥ 0 on the range); at large k (F → 1, M ~ 1/(5k)) the factor
# 1 − (k sin θ)² is formed as (1 − k sin θ)(1 + k sin θ), accurate to the working precision
# relative to 1, and M's factor θ* ~ 1/k is kept outside the sum, so M has full relative accuracy.
#
# Limits, from the same rule: k = 0: F = 0, M(0) = ∫_0^π 3/16 dθ (= 3π/16).  k → ∞ on θ = θ* x:
# kθ* → 1, k sin θ → x, cos θ → 1, so F → ∫_{−1}^{1} (3/4)(1 − x²) dx (= 1, which is also the
# normal load ∬σ dA) and kM → ∫ (3/16)(1 − x²)² dx (= 1/5).  On the axes the motion is therefore
# elementary: u ≡ 0 (k = ∞, du/dτ = 0): v = v_0 − 7F(∞)τ/(3π), τ* = 3πv_0/(7F(∞)); v ≡ 0 (k = 0):
# u = u_0 − 5μM(0)τ/(3π), τ* = 3πu_0/(5μM(0)).
#
# Smoothness in k.  For k ≤ 1 the θ-range is fixed and both densities are polynomials in k on each
# line: F = f_1 k + f_3 k³, M = m_0 + m_2 k² + m_4 k⁴ with the coefficients θ-integrals of the
# densities' coefficients — an entire function of k, evaluated on this branch only for k ≤ 1.  For
# k > 1 the range shrinks: compared with that polynomial, the lines |θ − π/2| ≲ δ = sqrt(2(k − 1))
# are lost, where the densities are O(δ²·δ²) (F: a² cos²θ, a² ≤ δ², cos²θ ≤ δ²; M: a⁴), so F and M
# differ from the continued polynomial by O(δ⁵) = O((k − 1)^(5/2)): C², with F''' ~ (k − 1)^(−1/2).
# Beyond k = 1, F and kM are analytic in z = 1/k for |z| < 1 and even in z (θ* = asin z is odd;
# k sin(θ* x) = sin(θ* x)/z, cos(θ* x) and kθ* are even), so F = F(∞) + O(k^(−2)) and
# kM = (kM)(∞) + O(k^(−2)).
#
# Reduction to one variable.  The rates are homogeneous of degree 0 in (u, v), so along the motion
# (k decreases from k_0 to 0; x = ln k)
#     dk/dτ = −D/(3πμu),   D(k) = 7F − 5μ²kM > 0,
#     d ln u/dx = α(k) = 5μ²kM/D,        dτ/dx = −u k b(k),   b = 3πμ/D,
# and the remaining slip time from a point of the motion is τ_rem = u k S(x) with S a function of
# k alone (the remaining time from (u, v) is u T(k) by homogeneity, T = kS).  d τ_rem/dx = u k b
# gives the linear ODE
#     dS/dx = b − (1 + α) S,     A(x) = ∫ α dx,   u(x) = u_0 e^(A(x) − A(x_0)),
# and τ* = u_0 k_0 S(ln k_0).  S is integrated in the direction of increasing x, from the end of
# slip (k → 0) to k_0, in which direction the ODE is stable (1 + α > 0).
#
# The end of slip, k ≤ K_T = 1/8: series in k.  At k → 0, α → α_0 = 5μ²m_0/(7f_1 − 5μ²m_0) ~ μ², so
# u ~ k^(α_0) and x = ln k → −∞ is an infinitely long tail.  There α = 5μ²M/P and kb = 3πμk/D =
# 3πμ/P are power series in k (P = D/k = 7(f_1 + f_3 k²) − 5μ²(m_0 + m_2 k² + m_4 k⁴)), and
# T = kS solves k dT/dk = kb − αT; its only solution bounded at k = 0 is the power series
#     T = Σ t_j k^j,   (j + α_0) t_j = β_j − Σ_{i=1..j} α_i t_{j−i},   β_j the coefficients of 3πμ/P
# (t_0 = β_0/α_0 = 3π/(5μm_0): the pivoting time 16/(5μ)).  The series converge for |k| below the
# nearest zero of P (|k| ≳ 1.3 for μ ≤ 1), so at K_T each term is ≲ 10× smaller than the last; the
# truncation is checked on the terms and raises if they have not decayed.  In the tail
#     A(k) = −α_0 ln(K_T/k) − Σ_{j≥1} α_j (K_T^j − k^j)/j,      τ_rem = u T(k).
#
# K_T ≤ k ≤ min(k_0, k_far): an implicit Runge–Kutta method, the s-stage Gauss–Legendre
# collocation method (order 2s; s ≈ 0.6·digits, 24 at dps = 30) for (S, A), at the working
# precision.  The ODE is linear in S, so each step solves the s×s linear system of the collocation
# conditions (in fixed-point integers).  Steps are controlled by step doubling: a step h and its two
# halves are computed, the halves are kept if the two results differ by ≤ 10^(−digits) (relative
# for S, absolute for A = ln u), and the next h follows from the error ∝ h^(2s+1).  No step crosses
# k = 1, where F and M are only C²:
#   * K_T ≤ k ≤ 1 in t = x: the polynomial branch is smooth up to and beyond the end k = 1;
#   * 1 ≤ k ≤ e in t = ζ = sqrt(x) (dx = 2ζ dζ).  On θ = θ* x the densities are entire functions
#     of (θ*, k), and θ* = π/2 − acos(1/k) with acos(1/k) = sqrt(k − 1)·(a function analytic at
#     k = 1); k − 1 = e^(ζ²) − 1 = ζ²·(analytic, ≠ 0), so sqrt(k − 1) and with it F, M, α, b are
#     analytic in ζ at ζ = 0: the (k − 1)^(5/2 + j) terms become odd powers ζ^(5 + 2j);
#   * k ≥ e in t = x: the singularities of the rates in the x-plane are at distance ≥ x (k = ±1,
#     i.e. x = iπm) or at the complex zeros of D, so the steps grow with x.
#
# k > k_far = 10^(digits/2 + 3): α and b are constant to the working precision (O(k^(−2)) from their
# limits at k = ∞), and the ODE is solved in closed form with those constants:
#     S = S_p + (S_far − S_p) e^(−(1+α)(x − x_far)),  S_p = b/(1 + α),   A = A_far + α (x − x_far),
# so the cost does not grow with k_0.
#
# The trajectory: (u, v) at τ is the point where τ_rem = τ* − τ.  τ_rem increases with x (its
# logarithmic derivative is b/S > 0), so the step (or the tail, or the far range) is found from the
# values at the step ends, x is solved by Newton's method — first on the collocation polynomial of
# the step (its dense output, ~half the digits), then with a fresh collocation step from the step
# start to the Newton iterate — and u = u_0 e^(A − A(x_0)), v = μ k u.  Near the end of slip
# v ~ (τ* − τ)^(14/(5μ²)) is astronomically small and ill-conditioned: an error δ in τ* moves ln v
# by κ δ/τ*, κ = (τ*/τ_rem)(1 + α) S/b (→ (τ*/τ_rem)(1 + 1/α_0) in the tail).  The point is
# recomputed with log10 κ more digits (cached solutions at each precision) until the working digits
# cover κ; if τ agrees with τ* to more digits than that can afford, ArithmeticError is raised.
#
# Cost (one core, dps = 30): ~600–1300 evaluations of F, M (0.2–0.7 ms each) and ~50–100 s×s
# solves, 1–3 s per τ*, for k_0 > K_T; ~0.02 s in the tail alone (k_0 ≤ 1/8).  A trajectory point
# reuses the cached solution (~0.1 s) unless the end of slip asks for more digits.

_TAIL_K = mpf(1) / 8           # the k-series of the tail is used for k ≤ 1/8
_EXACT_DIGITS = 8              # ODE tolerance 10^−(dps + 8); working precision dps + 12
_MAX_EXTRA_DIGITS = 80         # the trajectory's extra digits for the end of slip, at most


def _rk_stages(digits: int) -> int:
    """Stages of the collocation method for a tolerance of 10^(−digits): even, ≈ 0.6·digits (24 at dps 30)."""
    return max(16, 2 * math.ceil(0.3 * digits))


@lru_cache(maxsize=64)
def _gauss_legendre(n: int, prec: int) -> tuple:
    """The n-point Gauss–Legendre rule on [−1, 1] (n even): its n/2 nodes x > 0 and their weights.

    Newton's method on P_n (three-term recurrence) from Tricomi's guess cos(π(4i − 1)/(4n + 2)), at
    prec + 20 bits; w = 2/((1 − x²) P_n'(x)²).  The other nodes are −x, with the same weights.
    """
    if n < 2 or n % 2:
        raise ValueError(f"n must be an even number >= 2, got {n!r}")
    with mp.workprec(prec + 20):
        tiny = mp.ldexp(1, -prec - 12)
        out = []
        for i in range(1, n // 2 + 1):
            x = mp.cos(mp.pi * (4 * i - 1) / (4 * n + 2))
            for _ in range(100):
                p0, p1 = mp.one, x
                for j in range(2, n + 1):
                    p0, p1 = p1, ((2 * j - 1) * x * p1 - (j - 1) * p0) / j
                dp = n * (x * p1 - p0) / (x * x - 1)
                dx = p1 / dp
                x -= dx
                if abs(dx) <= tiny:
                    break
            else:
                raise QuadratureError(f"Gauss–Legendre nodes: Newton did not converge (n = {n})")
            out.append((x, 2 / ((1 - x * x) * dp * dp)))
    return tuple(out)


def _gl_log_bound(n: int, log_b) -> float:
    """min over ρ of ln[(64/15) B(ρ) ρ^(−2n)/(ρ² − 1)] with ln B(ρ) = log_b(ρ) (Trefethen's bound)."""
    best = math.inf
    for rho in (1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 24.0, 32.0, 48.0, 64.0, 96.0, 128.0):
        best = min(best, math.log(64 / 15) + log_b(rho) - 2 * n * math.log(rho) - math.log(rho * rho - 1))
    return best


def _theta_bounds(rho: float) -> tuple:
    """ln of the four bounds on E_ρ: (k ≤ 1: g_F/k, g_M; k > 1: g_F, g_M/θ*), see the notes."""
    b, a = (rho - 1 / rho) / 2, (rho + 1 / rho) / 2
    y = math.pi / 2 * b
    lc2 = 2 * (y + math.log1p(math.exp(-2 * y)) - math.log(2))       # ln cosh²Y
    lq = math.log((math.pi * a / 2) ** 2 + math.sinh(y) ** 2)          # ln Q
    l1c2 = math.log1p(math.exp(lc2)) if lc2 < 700 else lc2            # ln(1 + C²)
    l1q = math.log1p(math.exp(lq)) if lq < 700 else lq
    half_pi = math.log(math.pi / 2)
    return (half_pi + math.log(3 / 4) + lc2 + l1c2, half_pi + math.log(3 / 16) + 2 * l1c2,
            half_pi + math.log(3 / 4) + lc2 + l1q, math.log(3 / 16) + 2 * l1q)


class _ThetaRule:
    """The θ-rule at one precision: nodes, the k ≤ 1 lines, the error bounds, the limits."""

    __slots__ = ("nodes", "fixed", "target", "e1f", "e1m", "e2f", "e2m", "n")

    def __init__(self, prec: int):
        # value floors only choose n (F/k ≥ 1/2, M ≥ 1/10 for k ≤ 1; F ≥ 1/2, M/θ* ≥ 1/10 for k > 1);
        # each evaluation checks the bound against its own value
        log_target = -(prec - 8) * math.log(2)
        floors = (math.log(0.5), math.log(0.1), math.log(0.5), math.log(0.1))
        for n in range(8, 2000, 2):
            logs = [_gl_log_bound(n, lambda r, i=i: _theta_bounds(r)[i]) for i in range(4)]
            if all(lg - fl <= log_target for lg, fl in zip(logs, floors)):
                break
        else:
            raise QuadratureError(f"θ-rule: no n below 2000 for {prec} bits")
        self.n = n
        self.nodes = _gauss_legendre(n, prec)
        self.target = mp.ldexp(1, -(prec - 8))
        self.e1f, self.e1m, self.e2f, self.e2m = (mp.exp(lg) for lg in logs)
        # k ≤ 1: θ = (π/2)(1 + x) for the nodes x > 0 (θ ∈ (π/2, π)); ∫_0^π = π Σ_{x>0} w g(θ)
        self.fixed = []
        for x, w in self.nodes:
            c, s = mp.cos_sin(mp.pi / 2 * (1 + x))
            self.fixed.append((mp.pi * w, c * c, s * s))


@lru_cache(maxsize=16)
def _theta_rule(prec: int) -> _ThetaRule:
    with mp.workprec(prec):
        return _ThetaRule(prec)


def _law(k, rule: _ThetaRule) -> tuple:
    """(F(k), M(k)) for 0 ≤ k < ∞ by the θ-quadrature of the notes, at the working precision."""
    sF = sM = mp.zero
    if k <= 1:
        k2 = k * k
        for w, c2, s2 in rule.fixed:
            a2 = 1 - k2 * s2
            sF += w * c2 * a2
            sM += w * a2 * a2
        F, M = 3 * k * sF / 4, 3 * sM / 16
        err_F, err_M = k * rule.e1f, rule.e1m
    else:
        ts = mp.asin(1 / k)
        for x, w in rule.nodes:
            c, s = mp.cos_sin(ts * x)
            ks = k * s
            a2 = (1 - ks) * (1 + ks)
            sF += w * c * c * a2
            sM += w * a2 * a2
        F, M = 3 * k * ts * sF / 2, 3 * ts * sM / 8   # ∫_{−θ*}^{θ*} = 2θ* Σ_{x>0} w g(θ* x)
        err_F, err_M = rule.e2f, ts * rule.e2m
    if err_F > rule.target * F or err_M > rule.target * M:
        raise QuadratureError(f"θ-quadrature at k = {mp.nstr(k, 8)}: the error bound is not below the "
                              f"working precision ({rule.n} nodes)")
    return F, M


def _law_limits(rule: _ThetaRule) -> tuple:
    """(F(∞), lim kM) = (∫(3/4)(1 − x²) dx, ∫(3/16)(1 − x²)² dx) over [−1, 1], by the same rule."""
    sF = mp.fsum(w * (1 - x * x) for x, w in rule.nodes)
    sM = mp.fsum(w * (1 - x * x) ** 2 for x, w in rule.nodes)
    return 3 * sF / 2, 3 * sM / 8


def _law_coefficients(rule: _ThetaRule) -> tuple:
    """(f_1, f_3, m_0, m_2, m_4): F = f_1 k + f_3 k³, M = m_0 + m_2 k² + m_4 k⁴ on k ≤ 1.

    The θ-integrals (same rule) of the coefficients of the densities (3/4) k cos²θ (1 − k² sin²θ)
    and (3/16)(1 − k² sin²θ)² on each line.
    """
    f1 = 3 * mp.fsum(w * c2 for w, c2, _ in rule.fixed) / 4
    f3 = -3 * mp.fsum(w * c2 * s2 for w, c2, s2 in rule.fixed) / 4
    m0 = 3 * mp.fsum(w for w, _, _ in rule.fixed) / 16
    m2 = -3 * mp.fsum(w * s2 for w, _, s2 in rule.fixed) / 8
    m4 = 3 * mp.fsum(w * s2 * s2 for w, _, s2 in rule.fixed) / 16
    return f1, f3, m0, m2, m4


@lru_cache(maxsize=16)
def _rk_tableau(s: int, prec: int) -> tuple:
    """The s-stage Gauss–Legendre Runge–Kutta method on [0, 1]: (c, b, A, y, P).

    c_i = (1 + y_i)/2 at the Gauss nodes y_i of [−1, 1], b_i = w_i/2, and A_ij = ∫_0^{c_i} ℓ_j with
    ℓ_j the Lagrange basis; from ℓ_j(t) = b_j Σ_{m<s} (2m + 1) P_m(y_j) P_m(2t − 1) and
    ∫_0^c P_m(2t − 1) dt = (P_{m+1} − P_{m−1})(2c − 1)/(2(2m + 1)) (m ≥ 1; c for m = 0),
        A_ij = b_j [c_i + ½ Σ_{m=1}^{s−1} P_m(y_j) (P_{m+1}(y_i) − P_{m−1}(y_i))].
    P[i] = [P_0(y_i), …, P_s(y_i)].
    """
    half = _gauss_legendre(s, prec)
    with mp.workprec(prec + 10):
        ys = [-x for x, _ in half] + [x for x, _ in reversed(half)]
        ws = [w for _, w in half] + [w for _, w in reversed(half)]
        c = [(1 + y) / 2 for y in ys]
        b = [w / 2 for w in ws]
        P = [_legendre_values(y, s) for y in ys]
        A = [[b[j] * (c[i] + mp.fsum(P[j][m] * (P[i][m + 1] - P[i][m - 1]) for m in range(1, s)) / 2)
              for j in range(s)] for i in range(s)]
    return c, b, A, ys, P


def _legendre_values(y, n: int) -> list:
    """[P_0(y), …, P_n(y)]."""
    out = [mp.one, y]
    for j in range(2, n + 1):
        out.append(((2 * j - 1) * y * out[-1] - (j - 1) * out[-2]) / j)
    return out[: n + 1]


def _solve_fixed(A_fx: list, f_fx: list, r_fx: list, p: int) -> list:
    """Solve (I + diag(f) A) z = r in fixed point (ints scaled by 2^p; Gaussian elimination, pivoting).

    The collocation matrix has entries of size O(1) and is well conditioned (I plus h times a
    bounded matrix), so p = prec + 40 fraction bits carry the working precision through the
    O(s³) operations, which run at the speed of Python's integers instead of mpf arithmetic.
    """
    one = 1 << p
    n = len(r_fx)
    M = [[(f_fx[i] * A_fx[i][j]) >> p for j in range(n)] for i in range(n)]
    for i in range(n):
        M[i][i] += one
    r = list(r_fx)
    for col in range(n):
        piv = max(range(col, n), key=lambda i: abs(M[i][col]))
        if M[piv][col] == 0:
            raise ArithmeticError("collocation system is singular")
        if piv != col:
            M[col], M[piv] = M[piv], M[col]
            r[col], r[piv] = r[piv], r[col]
        row, d, rc = M[col], M[col][col], r[col]
        for i in range(col + 1, n):
            Mi = M[i]
            f = (Mi[col] << p) // d
            if f:
                for j in range(col + 1, n):
                    Mi[j] -= (f * row[j]) >> p
                r[i] -= (f * rc) >> p
    z = [0] * n
    for i in range(n - 1, -1, -1):
        Mi = M[i]
        acc = r[i] - sum((Mi[j] * z[j]) >> p for j in range(i + 1, n))
        z[i] = (acc << p) // Mi[i]
    return z


def _fx(x, p: int) -> int:
    return to_fixed(x._mpf_, p)


def _from_fx(n: int, p: int) -> mpf:
    return mp.mpf(from_man_exp(n, -p))


class _Step:
    """One accepted collocation step in the variable t ∈ [t0, t0 + h] (x = t, or x = t² near k = 1).

    S, A at the start, the stage slopes dS/dt (K) and dA/dt (dA), and S, A at the end.
    """

    __slots__ = ("kind", "t", "h", "S", "A", "K", "dA", "S1", "A1")

    def __init__(self, kind, t, h, S, A, K, dA, S1, A1):
        self.kind, self.t, self.h, self.S, self.A = kind, t, h, S, A
        self.K, self.dA, self.S1, self.A1 = K, dA, S1, A1

    def x_of(self, t):
        return t * t if self.kind == "z" else t


def _x_and_jacobian(kind: str, t) -> tuple:
    """x(t) and dx/dt: t = x, or t = ζ = sqrt(x) on the first segment past k = 1."""
    return (t * t, 2 * t) if kind == "z" else (t, mp.one)


class _ExactSlip:
    """The slip phase under the exact law from (u_0, v_0), u_0, v_0 > 0 (see the notes above)."""

    def __init__(self, mu, u0, v0, digits: int, stages: int = 0):
        self.mu, self.u0 = mu, u0
        self.tol = mp.mpf(10) ** (-digits)
        self.rule = _theta_rule(mp.prec)
        self.tab = _rk_tableau(stages or _rk_stages(digits), mp.prec)
        self.p = mp.prec + 40
        self.A_fx = [[_fx(a, self.p) for a in row] for row in self.tab[2]]
        self.evaluations = 0
        self.k0 = k0 = v0 / (mu * u0)
        self.x0 = x0 = mp.log(k0)
        self._tail_series(digits)
        self.x_t = x_t = mp.log(_TAIL_K)
        self.steps: list = []
        self.far = None
        if k0 <= _TAIL_K:
            self.A_end = self.tail_A(x0)
            self.stop = u0 * self.tail_T(k0)
            self._step_rem = []
            return
        S, A = self.tail_T(_TAIL_K) / _TAIL_K, mp.zero
        x_far = (mp.mpf(digits) / 2 + 3) * mp.ln10
        x_end = min(x0, x_far)
        S, A = self._integrate("x", x_t, min(x_end, mp.zero), S, A, mp.mpf(1) / 2)
        if x_end > 0:
            S, A = self._integrate("z", mp.zero, mp.sqrt(min(x_end, mp.one)), S, A, mp.mpf(1) / 2)
        if x_end > 1:
            S, A = self._integrate("x", mp.one, x_end, S, A, mp.mpf(1) / 2)
        if x0 > x_far:
            F_inf, kM_inf = _law_limits(self.rule)
            D = 7 * F_inf - 5 * mu**2 * kM_inf
            al, b = 5 * mu**2 * kM_inf / D, 3 * mp.pi * mu / D
            self.far = (x_far, S, A, al, b / (1 + al))
            S, A = self._far_values(x0)
        self.A_end = A
        self.stop = u0 * k0 * S
        self._step_rem = [self.rem_at(st.x_of(st.t), st.S, st.A) for st in self.steps]

    # --- the rates ---------------------------------------------------------------------------

    def rates(self, k) -> tuple:
        """(α, b) at k: α = 5μ²kM/D, b = 3πμ/D, D = 7F − 5μ²kM."""
        self.evaluations += 1
        F, M = _law(k, self.rule)
        kM = 5 * self.mu**2 * k * M
        D = 7 * F - kM
        return kM / D, 3 * mp.pi * self.mu / D

    # --- the tail k ≤ K_T ----------------------------------------------------------------------

    def _tail_series(self, digits: int) -> None:
        mu = self.mu
        f1, f3, m0, m2, m4 = _law_coefficients(self.rule)
        n = int(digits / 0.9) + 16
        for _attempt in range(2):
            P = [7 * f1 - 5 * mu**2 * m0, mp.zero, 7 * f3 - 5 * mu**2 * m2, mp.zero, -5 * mu**2 * m4]
            P += [mp.zero] * (n - len(P))
            rP = _s_recip(P[:n])
            Mser = ([m0, mp.zero, m2, mp.zero, m4] + [mp.zero] * n)[:n]
            al = [5 * mu**2 * c for c in _s_mul(Mser, rP)]
            be = [3 * mp.pi * mu * c for c in rP]
            t = []
            for j in range(n):
                t.append((be[j] - mp.fsum(al[i] * t[j - i] for i in range(1, j + 1))) / (j + al[0]))
            # the truncation: the last terms at K_T must be negligible
            ok = True
            for ser in (t, al, be):
                scale = max(abs(c) * _TAIL_K**j for j, c in enumerate(ser))
                tail = max(abs(ser[j]) * _TAIL_K**j for j in range(n - 6, n))
                ok = ok and tail <= self.tol * mp.mpf(10) ** -3 * scale
            if ok:
                break
            n *= 2
        else:
            raise QuadratureError("the k-series of the end of slip did not converge at k = 1/8")
        self.t_ser, self.al_ser, self.be_ser = t, al, be

    def tail_T(self, k):
        return _polyval(self.t_ser, k)

    def tail_A(self, lk):
        """A at ln k = lk ≤ ln K_T (A = 0 at K_T)."""
        k = mp.exp(lk)
        a = self.al_ser
        return (-a[0] * (mp.log(_TAIL_K) - lk)
                - mp.fsum(a[j] * (_TAIL_K**j - k**j) / j for j in range(1, len(a))))

    # --- the collocation steps -----------------------------------------------------------------

    def _gl_step(self, kind, t, h, S, A):
        """One s-stage Gauss–Legendre step of dS/dt = J (b − (1 + α) S), dA/dt = J α, J = dx/dt."""
        c, b, _, _, _ = self.tab
        p = self.p
        f_fx, r_fx, dA = [], [], []
        for ci in c:
            x, J = _x_and_jacobian(kind, t + ci * h)
            al, bb = self.rates(mp.exp(x))
            fac = J * (1 + al)
            f_fx.append(_fx(h * fac, p))
            r_fx.append(_fx(J * bb - fac * S, p))
            dA.append(J * al)
        # K_i = dS/dt at stage i = J_i b_i − J_i (1 + α_i)(S + h Σ_j A_ij K_j)
        K = [_from_fx(z, p) for z in _solve_fixed(self.A_fx, f_fx, r_fx, p)]
        S1 = S + h * mp.fsum(bi * Ki for bi, Ki in zip(b, K))
        A1 = A + h * mp.fsum(bi * ai for bi, ai in zip(b, dA))
        return _Step(kind, t, h, S, A, K, dA, S1, A1)

    def _integrate(self, kind, ta, tb, S, A, h):
        """Controlled steps in t from ta to tb (appended to self.steps); returns (S, A) at tb."""
        expo = mp.one / (2 * len(self.tab[0]) + 1)
        t = ta
        for _ in range(10000):
            if t >= tb:
                return S, A
            last = h >= tb - t
            if last:
                h = tb - t
            full = self._gl_step(kind, t, h, S, A)
            first = self._gl_step(kind, t, h / 2, S, A)
            second = self._gl_step(kind, t + h / 2, h / 2, first.S1, first.A1)
            err = max(abs(full.S1 - second.S1) / abs(second.S1), abs(full.A1 - second.A1))
            fac = mp.mpf(3) if err == 0 else min(mp.mpf(3), mp.mpf("0.9") * (self.tol / err) ** expo)
            if err <= self.tol:
                self.steps += [first, second]
                t = tb if last else t + h
                S, A = second.S1, second.A1
                h *= max(fac, mp.mpf("0.5"))
            else:
                h *= max(mp.mpf("0.1"), min(fac, mp.mpf("0.9")))
        raise QuadratureError("collocation: too many steps")

    # --- the far range -------------------------------------------------------------------------

    def _far_values(self, x) -> tuple:
        x_far, S_far, A_far, al, Sp = self.far
        return Sp + (S_far - Sp) * mp.exp(-(1 + al) * (x - x_far)), A_far + al * (x - x_far)

    # --- the trajectory ------------------------------------------------------------------------

    def rem_at(self, x, S, A):
        """τ_rem at the point x of the motion where S, A are known."""
        return self.u0 * mp.exp(A - self.A_end + x) * S

    def at_time(self, tau) -> tuple:
        """(u, v, κ) at 0 < τ < τ*: κ = (τ*/τ_rem)·d ln v/d ln τ_rem (the conditioning of v)."""
        rem = self.stop - tau
        target = mp.log(rem)
        if self.far is not None and rem >= self.rem_at(self.far[0], self.far[1], self.far[2]):
            x, u, ldv = self._solve_far(target)
        elif self.steps and rem > self._step_rem[0]:
            j = max(i for i, r in enumerate(self._step_rem) if r <= rem)
            x, u, ldv = self._solve_step(self.steps[j], target)
        else:
            x, u, ldv = self._solve_tail(target)
        v = self.mu * mp.exp(x) * u
        return u, v, self.stop / rem * ldv

    def _solve_far(self, target):
        x_far, _, _, al, Sp = self.far
        x = self.x0
        for _ in range(200):
            S, A = self._far_values(x)
            g = mp.log(self.rem_at(x, S, A))
            slope = al + 1 + (Sp - S) * (1 + al) / S      # d ln τ_rem/dx
            dx = (target - g) / slope
            x = min(x + dx, self.x0)
            if abs(dx) <= 16 * mp.eps * (1 + abs(x)):
                break
        else:
            raise ArithmeticError("sphere trajectory: Newton in the far range did not converge")
        S, A = self._far_values(x)
        return x, self.u0 * mp.exp(A - self.A_end), S / Sp

    def _dense(self, st: _Step, theta) -> tuple:
        """(S, A, dS/dt, dA/dt) of the step's collocation polynomial at t = st.t + θ h."""
        c, b, _, _, P = self.tab
        s = len(c)
        PY = _legendre_values(2 * theta - 1, s)
        Sv, Av, dS, dA = st.S, st.A, mp.zero, mp.zero
        for j in range(s):
            Pj = P[j]
            integral = b[j] * (theta + mp.fsum(Pj[m] * (PY[m + 1] - PY[m - 1]) for m in range(1, s)) / 2)
            basis = b[j] * mp.fsum((2 * m + 1) * Pj[m] * PY[m] for m in range(s))
            Sv += st.h * integral * st.K[j]
            Av += st.h * integral * st.dA[j]
            dS += basis * st.K[j]
            dA += basis * st.dA[j]
        return Sv, Av, dS, dA

    def _solve_step(self, st: _Step, target):
        # Newton in θ on the collocation polynomial (about half the digits) ...
        theta = mp.mpf(1) / 2
        for _ in range(100):
            Sv, Av, dS, dA = self._dense(st, theta)
            x, J = _x_and_jacobian(st.kind, st.t + theta * st.h)
            slope = (dA + J + dS / Sv) * st.h            # d ln τ_rem/dθ
            if slope <= 0:
                break
            dth = (target - mp.log(self.rem_at(x, Sv, Av))) / slope
            theta = min(max(theta + dth, mp.zero), mp.one)
            if abs(dth) <= mp.mpf(10) ** (-(mp.dps // 3)):
                break
        # ... then in x, each iterate with a fresh collocation step from the step start, and a
        # linearised last update (its error is the square of a step below 10^(−dps/2))
        x_lo, x_hi = st.x_of(st.t), st.x_of(st.t + st.h)
        x, _ = _x_and_jacobian(st.kind, st.t + theta * st.h)
        for _ in range(30):
            t = x if st.kind == "x" else mp.sqrt(x)
            if t > st.t:
                sub = self._gl_step(st.kind, st.t, t - st.t, st.S, st.A)
                S, A = sub.S1, sub.A1
            else:
                S, A = st.S, st.A
            al, b = self.rates(mp.exp(x))
            dx = (target - mp.log(self.rem_at(x, S, A))) / (b / S)   # d ln τ_rem/dx = b/S
            if abs(dx) <= mp.mpf(10) ** (-(mp.dps // 2) - 2):
                break
            x = min(max(x + dx, x_lo), x_hi)
        else:
            raise ArithmeticError("sphere trajectory: Newton on a collocation step did not converge")
        S *= 1 + (b - (1 + al) * S) / S * dx
        A += al * dx
        return x + dx, self.u0 * mp.exp(A - self.A_end), (1 + al) * S / b

    def _solve_tail(self, target):
        lk_top = min(self.x0, self.x_t)
        lA_top = self.A_end if self.x0 <= self.x_t else mp.zero
        g_top = mp.log(self.u0 * mp.exp(lA_top - self.A_end) * self.tail_T(mp.exp(lk_top)))
        lk = min(lk_top + (target - g_top) / self.al_ser[0], lk_top)
        for _ in range(200):
            k = mp.exp(lk)
            T = self.tail_T(k)
            g = mp.log(self.u0 * T) + self.tail_A(lk) - self.A_end
            slope = _polyval(self.be_ser, k) / T     # d ln τ_rem/d ln k = kb/T
            dl = (target - g) / slope
            lk = min(lk + dl, lk_top)
            if abs(dl) <= 16 * mp.eps * (1 + abs(lk) + abs(target) / slope):
                break
        else:
            raise ArithmeticError("sphere trajectory: Newton in the tail did not converge")
        k = mp.exp(lk)
        T = self.tail_T(k)
        u = self.u0 * mp.exp(self.tail_A(lk) - self.A_end)
        return lk, u, (1 + _polyval(self.al_ser, k)) * T / _polyval(self.be_ser, k)


@lru_cache(maxsize=64)
def _exact_slip(mu, u0, v0, digits: int) -> _ExactSlip:
    """The solution, cached per (μ, u_0, v_0, digits); the caller sets the working precision digits + 4."""
    return _ExactSlip(mu, u0, v0, digits)


def _exact_stop(mu, u0, v0, digits: int):
    """τ* under the exact law, at the working precision (axes from the law's own limits)."""
    rule = _theta_rule(mp.prec)
    if u0 == 0:
        return 3 * mp.pi * v0 / (7 * _law_limits(rule)[0])
    if v0 == 0:
        return 3 * mp.pi * u0 / (5 * mu * _law(mp.zero, rule)[1])
    return _exact_slip(mu, u0, v0, digits).stop


def _exact_point(mu, u0, v0, tau, digits: int):
    """(u, v, d): (u, v) at τ under the exact law and d, the digits the end of slip costs (None if
    τ is too close to τ* to tell which side it is on)."""
    rule = _theta_rule(mp.prec)
    if u0 == 0:   # k = ∞: du/dτ = −(5μ/3π) M(∞) = 0
        return mp.zero, max(v0 - 7 * _law_limits(rule)[0] * tau / (3 * mp.pi), mp.zero), 0
    if v0 == 0:   # k = 0: dv/dτ = −(7/3π) F(0) = 0
        return max(u0 - 5 * mu * _law(mp.zero, rule)[1] * tau / (3 * mp.pi), mp.zero), mp.zero, 0
    if tau == 0:
        return u0, v0, 0
    sol = _exact_slip(mu, u0, v0, digits)
    rem = sol.stop - tau
    fuzz = sol.stop * mp.mpf(10) ** (4 - digits)
    if rem <= fuzz:
        return (mp.zero, mp.zero, 0) if rem < -fuzz else (None, None, None)
    u, v, kappa = sol.at_time(tau)
    return u, v, mp.log10(kappa)


def sphere_stop_time(mu: object, u0: object, v0: object, law: str = "exact", dps: int = 30) -> mpf:
    """τ* from (u_0, v_0): the time at which u and v vanish (mpmath, first principles).

    ``law="exact"``: the sphere under the exact law (1.3)/(1.5), F and M by the θ-quadrature of
    the model and the slip by Gauss–Legendre collocation (see the notes); ``law="pade"``: the
    system (2.6) with the Padé fits (1.4)/(1.6), by Taylor series.  ``mu`` ∈ (0, 1], ``u0``,
    ``v0`` ≥ 0: floats are taken exactly (as binary64 values), decimal strings exactly to the
    working precision.
    """
    law, dps = _check_law(law), _check_dps(dps)
    with mp.workdps(dps + _SPHERE_GUARD):
        m_, u_, v_ = _sphere_values(mu, u0, v0)
        if law == "exact":
            out = _exact_stop(m_, u_, v_, dps + _EXACT_DIGITS)
        elif u_ == 0 or v_ == 0:
            out = 3 * mp.pi * v_ / 7 if u_ == 0 else 16 * u_ / (5 * m_)
        else:
            out = _slip_solution(m_, u_, v_, dps + _SPHERE_GUARD).stop
    with mp.workdps(dps):
        return +out


def sphere_trajectory(mu: object, u0: object, v0: object, tau: object, law: str = "exact",
                      dps: int = 30) -> tuple:
    """(u, v) at time τ from (u_0, v_0); (0, 0) for τ ≥ τ*.

    ``law`` as in :func:`sphere_stop_time`.  For the exact law the end of slip, where
    v ~ (τ* − τ)^(14/(5μ²)) may be astronomically small, is resolved by recomputing with as many
    more digits as its conditioning costs (ArithmeticError if that would take more than dps + 92 digits).
    """
    law, dps = _check_law(law), _check_dps(dps)
    with mp.workdps(dps + _SPHERE_GUARD):
        m_, u_, v_ = _sphere_values(mu, u0, v0)
        t_ = _parse_nonneg("tau", tau)
        if law == "pade":
            if u_ == 0 or v_ == 0:
                u = max(u_ - 5 * m_ * t_ / 16, 0) if u_ > 0 else mp.zero
                v = max(v_ - 7 * t_ / (3 * mp.pi), 0) if v_ > 0 and u_ == 0 else mp.zero
            else:
                s = _slip_solution(m_, u_, v_, dps + _SPHERE_GUARD)
                u, v = (mp.zero, mp.zero) if t_ >= s.stop else s.at_time(t_)[:2]
            with mp.workdps(dps):
                return +u, +v
    extra = 0
    while True:
        with mp.workdps(dps + _SPHERE_GUARD + extra):
            m_, u_, v_ = _sphere_values(mu, u0, v0)
            t_ = _parse_nonneg("tau", tau)
            u, v, cost = _exact_point(m_, u_, v_, t_, dps + _EXACT_DIGITS + extra)
        if cost is None:            # τ within the working precision of τ*
            new = extra + 15
        elif cost <= extra + 6:      # the result has ≥ dps + 2 correct digits
            break
        else:
            new = max(int(mp.ceil(cost)) - 2, extra + 5)
        if new > _MAX_EXTRA_DIGITS:
            raise ArithmeticError(f"tau is too close to the end of slip τ*: the point needs more than "
                                  f"{dps + _MAX_EXTRA_DIGITS} digits")
        extra = new
    with mp.workdps(dps):
        return +u, +v


def sphere_slip_distance(mu: object, u0: object, v0: object, tau: object, law: str = "pade",
                         dps: int = 30) -> mpf:
    """S = ∫_0^τ v dτ', the path slid by the contact point up to τ (its total for τ ≥ τ*).

    Only ``law="pade"``: the system (2.6) with the fits (1.4)/(1.6), S integrated along with τ by
    the same Taylor series (dS/dw = q e^(2L) B) and summed in closed form in the q-series tail
    (S_rem = C² Σ (G²B)_k q^(k+2α_0+1)/(k+2α_0+1)).  On the axes: S = v_0 t − (7/(3π)) t²/2,
    t = min(τ, 3πv_0/7) (u_0 = 0), and S = 0 (v_0 = 0).  Arguments as in :func:`sphere_trajectory`.
    """
    if law != "pade":
        _check_law(law)
        raise ValueError("law must be 'pade' for sphere_slip_distance (the exact law's slip distance is "
                         "not offered here: integrate v of sphere_trajectory)")
    dps = _check_dps(dps)
    with mp.workdps(dps + _SPHERE_GUARD):
        m_, u_, v_ = _sphere_values(mu, u0, v0)
        t_ = _parse_nonneg("tau", tau)
        if u_ == 0 or v_ == 0:
            nu = 7 / (3 * mp.pi)
            t = min(t_, v_ / nu)
            out = v_ * t - nu * t**2 / 2 if u_ == 0 else mp.zero
        else:
            s = _slip_solution(m_, u_, v_, dps + _SPHERE_GUARD)
            out = s.distance if t_ >= s.stop else s.at_time(t_)[2]
    with mp.workdps(dps):
        return +out


#: The names of the design (``reference.stop_time``, ``reference.trajectory``, ``reference.slip_distance``).
stop_time = sphere_stop_time
trajectory = sphere_trajectory
slip_distance = sphere_slip_distance
__all__ += ["sphere_stop_time", "sphere_trajectory", "sphere_slip_distance", "stop_time", "trajectory",
            "slip_distance"]
