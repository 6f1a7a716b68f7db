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
# On the axes the motion is elementary: u ≡ 0, v = v_0 − 7τ/(3π); v ≡ 0, u = u_0 − 5μτ/16.

_SPHERE_GUARD = 12
_TAYLOR_STEP = mpf(1) / 2


def _parse_nonneg(name: str, value: object, positive: bool = False) -> mpf:
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, str, mpf)):
        raise ValueError(f"{name} must be a real number, got {type(value).__name__} {value!r}")
    x = mp.mpf(value)
    if mp.isnan(x) or mp.isinf(x):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if x < 0 or (positive and x == 0):
        raise ValueError(f"{name} must be {'positive' if positive else '>= 0'}, got {value!r}")
    return x


def _sphere_inputs(mu, u0, v0, dps):
    dps = _check_dps(dps)
    out = [_parse_nonneg("mu", mu, positive=True), _parse_nonneg("u0", u0), _parse_nonneg("v0", v0)]
    if out[0] > 1:
        raise ValueError(f"mu must be at most 1 (μ = ε/R), got {mu!r}")
    return dps, out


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
        self.steps = []                    # (w_start, h, L series, τ series)
        w, L, T = mp.zero, mp.log(u0), mp.zero
        w_tail = max(self.y0 - mp.log(q_t), mp.zero)
        while w < w_tail:
            h = min(_TAYLOR_STEP, w_tail - w)
            q_c = mp.exp(self.y0 - w)
            qser = [q_c * (-1) ** k / mp.factorial(k) for k in range(n)]
            A, B = _rates_series(mu, qser)
            Ls = _s_integrate(A, L)
            Ts = _s_integrate(_s_mul(_s_exp(Ls, mp.exp(L)), B), T)
            self.steps.append((w, h, Ls, Ts))
            w, L, T = w + h, _polyval(Ls, h), _polyval(Ts, h)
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

    def tail_time(self, q):
        """Remaining time from the point q ≤ q_t of the orbit."""
        a0 = self.alpha[0]
        return self.C * mp.fsum(c * q ** (k + a0) / (k + a0) for k, c in enumerate(self.GB))

    def tail_L(self, q):
        return mp.log(self.C) + self.alpha[0] * mp.log(q) + _polyval(self.logG, q)

    def at_time(self, tau):
        """(u, v) at τ (0 ≤ τ < τ*)."""
        if tau <= self.T_tail:
            for w0, h, Ls, Ts in self.steps:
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
            return u, u * mp.exp(self.y0 - w0 - x)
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
        return u, q * u


@lru_cache(maxsize=256)
def _slip_solution(mu, u0, v0, dps):
    return _SlipSolution(mu, u0, v0, dps)


def sphere_stop_time(mu: object, u0: object, v0: object, dps: int = 30) -> mpf:
    """τ* of (2.6) from (u_0, v_0): the time at which u and v vanish (mpmath, first principles).

    ``mu`` ∈ (0, 1], ``u0``, ``v0`` ≥ 0 (floats are taken exactly, as binary64 values).
    """
    dps, (m_, u_, v_) = _sphere_inputs(mu, u0, v0, dps)
    with mp.workdps(dps + _SPHERE_GUARD):
        if u_ == 0 or v_ == 0:
            out = 3 * mp.pi * v_ / 7 if u_ == 0 else 16 * u_ / (5 * m_)
        else:
            out = _slip_solution(m_, u_, v_, dps + _SPHERE_GUARD).stop
    with mp.workdps(dps):
        return +out


def sphere_trajectory(mu: object, u0: object, v0: object, tau: object, dps: int = 30) -> tuple:
    """(u, v) of (2.6) at time τ from (u_0, v_0), by Taylor-series integration (see the notes above)."""
    dps, (m_, u_, v_) = _sphere_inputs(mu, u0, v0, dps)
    t_ = _parse_nonneg("tau", tau)
    with mp.workdps(dps + _SPHERE_GUARD):
        if u_ == 0 or v_ == 0:
            u = max(u_ - 5 * m_ * t_ / 16, 0) if u_ > 0 else mp.zero
            v = max(v_ - 7 * t_ / (3 * mp.pi), 0) if v_ > 0 and u_ == 0 else mp.zero
        else:
            s = _slip_solution(m_, u_, v_, dps + _SPHERE_GUARD)
            u, v = (mp.zero, mp.zero) if t_ >= s.stop else s.at_time(t_)
    with mp.workdps(dps):
        return +u, +v


#: The names of the design (``reference.stop_time``, ``reference.trajectory``).
stop_time = sphere_stop_time
trajectory = sphere_trajectory
__all__ += ["sphere_stop_time", "sphere_trajectory", "stop_time", "trajectory"]
