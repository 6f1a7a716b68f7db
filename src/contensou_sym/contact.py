"""Coulomb friction integrated over a Hertz contact: Q_n(θ, k), F(k), M(k), M_h(k).

The derivation starts from the model, not from the paper's results:

* the Hertz normal pressure on the contact circle of radius ε (section 1),

      σ(ρ) = 3N / (2π ε²) · sqrt(1 − ρ²/ε²);

* the slip of the contact is a rotation with angular velocity ω about the instantaneous
  centre of velocities I, at distance h = v/ω from the contact centre C (v is the slip speed
  of C); we put I at the origin and C at (h, 0);
* Coulomb's law for each element: the elementary force has magnitude f σ dA and is opposite
  to the local slip velocity ω ẑ × (P − I).

Polar coordinates (r, θ) about I with q = r/ε turn the double integral (1.1) into inner
integrals over the chord of the disk on the ray θ, Q_n(θ, k) (eq. 1.2), which are elementary,
and outer θ-integrals, which are elementary too.  All results are dimensionless:

    force()            F / (N f)       — eq. (1.3)
    moment()           M / (N f ε)     — moment about the contact centre C, eq. (1.5)
    moment_about_ic()  M_h / (N f ε)   — moment about the instantaneous centre I

each a ``Piecewise`` in k = h/ε with the branches k ≤ 1 (I inside the contact) and k > 1.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ._args import integer, show
from .calculus import DerivationError, definite_integral, is_zero
from .symbols import N, a, eps, f, h, k, omega, q, rho, t, theta, x, y

__all__ = [
    "hertz_pressure",
    "slip_velocity",
    "elementary_force",
    "radicand",
    "half_chord",
    "chord_ends",
    "theta_star",
    "Q",
    "force_per_area",
    "normal_load",
    "force_density",
    "transverse_force_density",
    "moment_density",
    "moment_about_ic_density",
    "theta_integral",
    "force",
    "moment",
    "moment_about_ic",
    "transverse_force",
    "branches",
    "QUANTITIES",
    "quantity",
    "asin_sqrt_parts",
]


# ---------------------------------------------------------------- the model ---------------------

def hertz_pressure() -> sp.Expr:
    """Hertz normal stress σ(ρ) = 3N/(2πε²) · sqrt(1 − ρ²/ε²) on the contact circle (section 1)."""
    return 3 * N / (2 * sp.pi * eps**2) * sp.sqrt(1 - rho**2 / eps**2)


def slip_velocity() -> sp.Matrix:
    """Slip velocity ω ẑ × (P − I) of the point P = (x, y), with I at the origin."""
    return sp.Matrix([0, 0, omega]).cross(sp.Matrix([x, y, 0]))[:2, 0]


def elementary_force() -> sp.Matrix:
    """Coulomb's law: dF/dA = −f σ · (slip velocity)/|slip velocity| at P = (x, y).

    σ is evaluated at ρ = |P − C| with C = (h, 0).
    """
    w = slip_velocity()
    sigma = hertz_pressure().subs(rho, sp.sqrt((x - h) ** 2 + y**2))
    return -f * sigma * w / sp.sqrt(w.dot(w))


def _polar(expr: sp.Expr) -> sp.Expr:
    """Substitute x = ε q cos θ, y = ε q sin θ, h = ε k (q ≥ 0 on a ray from I)."""
    qp = sp.Symbol("q", positive=True)
    out = expr.subs({x: eps * qp * sp.cos(theta), y: eps * qp * sp.sin(theta), h: eps * k})
    return sp.simplify(out).subs(qp, q)


def radicand() -> sp.Expr:
    """1 − ρ²/ε² in the (θ, q) variables: −q² + 2qk cos θ + 1 − k² (under the root in 1.2)."""
    r2 = _polar((x - h) ** 2 + y**2) / eps**2
    return sp.expand(sp.simplify(1 - r2))


def half_chord() -> sp.Expr:
    """a(θ, k) = sqrt(1 − k² sin²θ): the radicand is a² − (q − k cos θ)²."""
    return sp.sqrt(1 - k**2 * sp.sin(theta) ** 2)


def chord_ends() -> tuple[sp.Expr, sp.Expr]:
    """q_∓ = k cos θ ∓ sqrt(1 − k² sin²θ): where the ray θ from I crosses the contact circle (1.2)."""
    return k * sp.cos(theta) - half_chord(), k * sp.cos(theta) + half_chord()


def theta_star() -> sp.Expr:
    """θ*, with sin θ* = ε/h = 1/k: the half-angle under which the contact is seen from I (k > 1)."""
    return sp.asin(1 / k)


# ---------------------------------------------------------------- inner integrals ---------------

def _check_completed_square() -> None:
    completed = half_chord() ** 2 - (q - k * sp.cos(theta)) ** 2
    if not is_zero(radicand() - completed):
        raise DerivationError("the radicand is not a² − (q − k cos θ)²")


def Q(n: int) -> sp.Expr:
    """Inner integral (1.2): Q_n(θ, k) = ∫_{q−}^{q+} sqrt(−q² + 2qk cos θ + 1 − k²) q^n dq.

    Evaluated by completing the square, q = t + k cos θ, so that the radicand is a² − t² with
    a = sqrt(1 − k² sin²θ) and the chord is t ∈ [−a, a]; the antiderivative in t is checked by
    differentiation.  Closed forms: Q_1 = (π/2) k cos θ · a², Q_2 = (π/8) a² (a² + 4k² cos²θ).
    ``n`` is an integer >= 0 (int or NumPy integer; not bool).
    """
    return _Q(integer("n", n, minimum=0))


@lru_cache(maxsize=None)
def _Q(n: int) -> sp.Expr:
    _check_completed_square()
    integrand = sp.sqrt(a**2 - t**2) * (t + k * sp.cos(theta)) ** n
    value = definite_integral(integrand, t, -a, a)
    return sp.factor(value.subs(a, half_chord()))


# ---------------------------------------------------------------- θ-densities -------------------
# Each density is the θ-integrand of a dimensionless quantity, per unit angle, with the factor
# 3/(2π) of the Hertz pressure included.  In polar coordinates about I the element at (q, θ) has
# area ε² q dq dθ; the unit slip direction there is (−sin θ, cos θ) and C moves along +y.

def _per_area(component: sp.Expr) -> sp.Expr:
    """A component of dF/dA in polar variables, divided by the pressure amplitude N f/ε²."""
    return _polar(component) * eps**2 / (N * f)


def force_per_area() -> sp.Expr:
    """Integrand of (1.1): the component of dF/dA opposite to the slip of C, f σ cos θ, in (θ, q)."""
    return _polar(-elementary_force()[1])


def normal_load() -> sp.Expr:
    """∬ σ dA over the contact circle, in polar coordinates about C: equals N (Hertz normalisation)."""
    r = sp.Symbol("r", positive=True)
    sigma = hertz_pressure().subs(rho, r)
    radial = definite_integral(sigma * r, r, 0, eps)
    return sp.simplify(2 * sp.pi * radial)


def force_density() -> sp.Expr:
    """θ-integrand of F/(Nf): (3/2π) cos θ · Q_1(θ, k)  (the printed (1.2) omits the cos θ).

    Derived from the component of the elementary force opposite to the slip of C (−y):
    −dF_y/dA = f σ cos θ, times the area element q dq dθ.
    """
    fy = force_per_area() * eps**2 / (N * f)
    sqrt_rad = sp.sqrt(radicand())
    weight = sp.simplify(fy / sqrt_rad)  # (3/2π) cos θ
    if weight.has(q):
        raise DerivationError(f"force weight depends on q: {weight}")
    return weight * Q(1)


def transverse_force_density() -> sp.Expr:
    """θ-integrand of the force component along the line IC (x): odd in θ, so it integrates to 0."""
    fx = _per_area(-elementary_force()[0])
    weight = sp.simplify(fx / sp.sqrt(radicand()))
    return weight * Q(1)


def moment_about_ic_density() -> sp.Expr:
    """θ-integrand of M_h/(Nfε): (3/2π) Q_2(θ, k).

    The moment about I of the element is |P − I| × (f σ dA) = ε q · f σ ε² q dq dθ.
    """
    force_magnitude = sp.simplify(sp.sqrt(_per_area(elementary_force()[0]) ** 2
                                          + _per_area(elementary_force()[1]) ** 2))
    weight = sp.simplify(force_magnitude / sp.sqrt(radicand()))  # 3/(2π)
    if weight.has(q):
        raise DerivationError(f"moment weight depends on q: {weight}")
    return weight * Q(2)


def moment_density() -> sp.Expr:
    """θ-integrand of M/(Nfε), the moment about the contact centre C.

    The lever of the element about C is the z-component of (P − C) × dF, i.e.
    −(3/2π)(q² − k q cos θ) per unit sqrt(radicand) dq dθ, so the density is
    (3/2π)(Q_2 − k cos θ Q_1) (the sign makes M > 0 when it opposes ω).
    """
    dF = elementary_force()
    lever = sp.Matrix([x - h, y, 0]).cross(sp.Matrix([dF[0], dF[1], 0]))[2]
    per_area = -_per_area(lever) / eps
    coeff = sp.Poly(sp.expand(sp.simplify(per_area / sp.sqrt(radicand()))), q)
    # per_area/sqrt(radicand) = c_1 q + c_0 (dA = ε² q dq dθ supplies one more power of q)
    c = {m[0]: co for m, co in zip(coeff.monoms(), coeff.coeffs())}
    if set(c) - {0, 1}:
        raise DerivationError(f"unexpected lever polynomial {coeff}")
    return sp.simplify(c.get(1, 0) * Q(2) + c.get(0, 0) * Q(1))


# ---------------------------------------------------------------- θ-integrals -------------------

def theta_integral(density: sp.Expr) -> sp.Piecewise:
    """∫ density dθ over the directions from I that meet the contact, as a Piecewise in k.

    * k ≤ 1 (I inside the contact): every line through I meets the disk in one chord
      q ∈ [q−, q+] with q− ≤ 0 ≤ q+; the point with q < 0 is the point |q| on the ray θ + π,
      and each density is invariant under (q, θ) → (−q, θ + π), so θ ∈ [0, π] covers the disk once.
    * k > 1: the ray θ meets the disk iff |sin θ| ≤ 1/k, i.e. θ ∈ [−θ*, θ*]; both q± > 0.
    """
    inner = definite_integral(sp.expand(density), theta, 0, sp.pi)
    outer = definite_integral(sp.expand(density), theta, -theta_star(), theta_star())
    return sp.Piecewise((sp.factor(sp.simplify(inner)), k <= 1), (_tidy(outer), True))


def _tidy(expr: sp.Expr) -> sp.Expr:
    """Collect a k > 1 result as A(k)·asin(1/k) + B(k)·sqrt(k² − 1) with A, B rational."""
    expr = sp.expand(sp.simplify(expr))
    s = sp.sqrt(k**2 - 1)
    expr = sp.collect(expr, [sp.asin(1 / k), s], evaluate=True)
    return expr


@lru_cache(maxsize=None)
def force() -> sp.Piecewise:
    """F/(Nf) as a Piecewise in k: the sliding friction force, eq. (1.3)."""
    return theta_integral(force_density())


@lru_cache(maxsize=None)
def moment_about_ic() -> sp.Piecewise:
    """M_h/(Nfε) as a Piecewise in k: the friction moment about the instantaneous centre."""
    return theta_integral(moment_about_ic_density())


@lru_cache(maxsize=None)
def moment() -> sp.Piecewise:
    """M/(Nfε) as a Piecewise in k: the pivoting friction moment about the contact centre, eq. (1.5)."""
    return theta_integral(moment_density())


@lru_cache(maxsize=None)
def transverse_force() -> sp.Piecewise:
    """The force component along IC, per Nf: zero on both branches (symmetry, section 1)."""
    return theta_integral(transverse_force_density())


QUANTITIES = ("force", "moment", "moment_about_ic")


def quantity(name: str) -> sp.Piecewise:
    """The Piecewise for ``name`` ∈ {"force", "moment", "moment_about_ic"}."""
    table = {"force": force, "moment": moment, "moment_about_ic": moment_about_ic}
    if not isinstance(name, str) or name not in table:  # a list is not hashable: no TypeError
        raise ValueError(f"quantity must be one of {QUANTITIES}, got {show(name)}")
    return table[name]()


def branches(name: str) -> tuple[sp.Expr, sp.Expr]:
    """(expression for k ≤ 1, expression for k > 1) of a quantity."""
    pw = quantity(name)
    return pw.args[0].expr, pw.args[1].expr


@lru_cache(maxsize=None)
def asin_sqrt_parts(name: str) -> tuple[sp.Expr, sp.Expr]:
    """(A, B), rational in k, with the k > 1 branch of ``name`` = A(k)·asin(1/k) + B(k)·sqrt(k² − 1).

    Raises :class:`DerivationError` if the branch is not of that form or the parts do not rebuild it.
    """
    _, outer = branches(name)
    asin, root = sp.asin(1 / k), sp.sqrt(k**2 - 1)
    expanded = sp.expand(outer)
    A, B = expanded.coeff(asin), expanded.coeff(root)
    if any(p.has(asin) or p.has(root) or not p.is_rational_function(k) for p in (A, B)):
        raise DerivationError(f"{name}: k > 1 branch is not A·asin(1/k) + B·sqrt(k²−1)")
    if not is_zero(outer - A * asin - B * root):
        raise DerivationError(f"{name}: A·asin(1/k) + B·sqrt(k²−1) does not rebuild the branch")
    return sp.factor(A), sp.factor(B)
