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

``pressure="uniform"`` replaces the Hertz pressure by the uniform one of a flat circular punch,
σ = N/(πε²) (a coin, a puck); everything else is the same derivation.  The chord integrals stay
elementary, but the θ-integrals become complete elliptic integrals K(m), E(m) (SymPy's
``elliptic_k``, ``elliptic_e``, parameter m = k² for k ≤ 1 and m = 1/k² for k > 1), each reduced by
a checked Legendre ansatz (:func:`calculus.elliptic_antiderivative`).
"""

from __future__ import annotations


import sympy as sp

from ..base.args import PRESSURES, choice, integer, show
from ..base.args import pressure as pressure_name
from .calculus import DerivationError, definite_integral, elliptic_antiderivative, is_zero
from .symbols import N, a, eps, f, h, k, omega, phi, q, rho, t, theta, x, y
from ..base.store import stored

__all__ = [
    "PRESSURES",
    "pressure_law",
    "hertz_pressure",
    "uniform_pressure",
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
    """Hertz normal stress σ(ρ) = 3N/(2πε²) · sqrt(1 − ρ²/ε²) on the contact circle (section 1).

    >>> hertz_pressure()
    3*N*sqrt(1 - rho**2/epsilon**2)/(2*pi*epsilon**2)
    """
    return 3 * N / (2 * sp.pi * eps**2) * sp.sqrt(1 - rho**2 / eps**2)


def uniform_pressure() -> sp.Expr:
    """Uniform normal stress σ = N/(πε²) of a flat punch on the contact circle ρ ≤ ε.

    >>> uniform_pressure()
    N/(pi*epsilon**2)
    """
    return N / (sp.pi * eps**2) + 0 * rho


#: the pressure's edge exponent α in σ ∝ (1 − ρ²/ε²)^α
_EDGE = {"hertz": sp.Rational(1, 2), "uniform": sp.Integer(0)}


def pressure_law(pressure: str = "hertz") -> sp.Expr:
    """σ(ρ) for ``pressure`` ∈ {"hertz", "uniform"}.

    >>> pressure_law("uniform")
    N/(pi*epsilon**2)
    >>> pressure_law("flat")
    Traceback (most recent call last):
        ...
    ValueError: pressure must be one of 'hertz', 'uniform', got 'flat'
    """
    return {"hertz": hertz_pressure, "uniform": uniform_pressure}[pressure_name(pressure)]()


def _edge_factor(pressure: str) -> sp.Expr:
    """(1 − ρ²/ε²)^α in the (θ, q) variables: what the θ-densities divide the element by."""
    return radicand() ** _EDGE[pressure]


def slip_velocity() -> sp.Matrix:
    """Slip velocity ω ẑ × (P − I) of the point P = (x, y), with I at the origin.

    >>> slip_velocity()
    Matrix([
    [-omega*y],
    [ omega*x]])
    """
    return sp.Matrix([0, 0, omega]).cross(sp.Matrix([x, y, 0]))[:2, 0]


def elementary_force(pressure: str = "hertz") -> sp.Matrix:
    """Coulomb's law: dF/dA = −f σ · (slip velocity)/|slip velocity| at P = (x, y).

    σ is evaluated at ρ = |P − C| with C = (h, 0).

    >>> sp.simplify(elementary_force("uniform").norm())      # |dF/dA| = f σ
    N*f/(pi*epsilon**2)
    """
    w = slip_velocity()
    sigma = pressure_law(pressure).subs(rho, sp.sqrt((x - h) ** 2 + y**2))
    return -f * sigma * w / sp.sqrt(w.dot(w))


def _polar(expr: sp.Expr) -> sp.Expr:
    """Substitute x = ε q cos θ, y = ε q sin θ, h = ε k (q ≥ 0 on a ray from I)."""
    qp = sp.Symbol("q", positive=True)
    out = expr.subs({x: eps * qp * sp.cos(theta), y: eps * qp * sp.sin(theta), h: eps * k})
    return sp.simplify(out).subs(qp, q)


def radicand() -> sp.Expr:
    """1 − ρ²/ε² in the (θ, q) variables: −q² + 2qk cos θ + 1 − k² (under the root in 1.2).

    >>> radicand()
    -k**2 + 2*k*q*cos(theta) - q**2 + 1
    """
    r2 = _polar((x - h) ** 2 + y**2) / eps**2
    return sp.expand(sp.simplify(1 - r2))


def half_chord() -> sp.Expr:
    """a(θ, k) = sqrt(1 − k² sin²θ): the radicand is a² − (q − k cos θ)².

    >>> half_chord()
    sqrt(-k**2*sin(theta)**2 + 1)
    """
    return sp.sqrt(1 - k**2 * sp.sin(theta) ** 2)


def chord_ends() -> tuple[sp.Expr, sp.Expr]:
    """q_∓ = k cos θ ∓ sqrt(1 − k² sin²θ): where the ray θ from I crosses the contact circle (1.2).

    >>> chord_ends()
    (k*cos(theta) - sqrt(-k**2*sin(theta)**2 + 1), k*cos(theta) + sqrt(-k**2*sin(theta)**2 + 1))
    """
    return k * sp.cos(theta) - half_chord(), k * sp.cos(theta) + half_chord()


def theta_star() -> sp.Expr:
    """θ*, with sin θ* = ε/h = 1/k: the half-angle under which the contact is seen from I (k > 1).

    >>> theta_star().subs(k, 2)
    pi/6
    """
    return sp.asin(1 / k)


# ---------------------------------------------------------------- inner integrals ---------------

def _check_completed_square() -> None:
    completed = half_chord() ** 2 - (q - k * sp.cos(theta)) ** 2
    if not is_zero(radicand() - completed):
        raise DerivationError("the radicand is not a² − (q − k cos θ)²")


def Q(n: int, pressure: str = "hertz") -> sp.Expr:
    """Inner integral (1.2): Q_n(θ, k) = ∫_{q−}^{q+} sqrt(−q² + 2qk cos θ + 1 − k²) q^n dq.

    Evaluated by completing the square, q = t + k cos θ, so that the radicand is a² − t² with
    a = sqrt(1 − k² sin²θ) and the chord is t ∈ [−a, a]; the antiderivative in t is checked by
    differentiation.  Closed forms: Q_1 = (π/2) k cos θ · a², Q_2 = (π/8) a² (a² + 4k² cos²θ).
    ``n`` is an integer >= 0 (int or NumPy integer; not bool).  For ``pressure="uniform"`` the
    weight sqrt(radicand) is replaced by 1 (σ ∝ radicand^α with α = 0): Q_1 = 2a k cos θ,
    Q_2 = 2a³/3 + 2a k² cos²θ.

    >>> Q(1)                                    # (π/2) k cos θ · a²
    -pi*k*(k*sin(theta) - 1)*(k*sin(theta) + 1)*cos(theta)/2
    >>> Q(-1)
    Traceback (most recent call last):
        ...
    ValueError: n must be >= 0, got -1
    """
    return _Q(integer("n", n, minimum=0), pressure_name(pressure))


@stored
def _Q(n: int, pressure: str = "hertz") -> sp.Expr:
    _check_completed_square()
    integrand = (a**2 - t**2) ** _EDGE[pressure] * (t + k * sp.cos(theta)) ** n
    value = definite_integral(integrand, t, -a, a)
    return sp.factor(value.subs(a, half_chord()))


# ---------------------------------------------------------------- θ-densities -------------------
# Each density is the θ-integrand of a dimensionless quantity, per unit angle, with the pressure's
# amplitude included (3/(2π) for Hertz, 1/π for uniform).  In polar coordinates about I the element
# at (q, θ) has area ε² q dq dθ; the unit slip direction there is (−sin θ, cos θ) and C moves along +y.

def _per_area(component: sp.Expr) -> sp.Expr:
    """A component of dF/dA in polar variables, divided by the pressure amplitude N f/ε²."""
    return _polar(component) * eps**2 / (N * f)


def force_per_area(pressure: str = "hertz") -> sp.Expr:
    """Integrand of (1.1): the component of dF/dA opposite to the slip of C, f σ cos θ, in (θ, q).

    >>> force_per_area()
    3*N*f*sqrt(-k**2 + 2*k*q*cos(theta) - q**2 + 1)*cos(theta)/(2*pi*epsilon**2)
    """
    return _polar(-elementary_force(pressure)[1])


def normal_load(pressure: str = "hertz") -> sp.Expr:
    """∬ σ dA over the contact circle, in polar coordinates about C: equals N (the normalisation).

    >>> normal_load(), normal_load("uniform")
    (N, N)
    """
    r = sp.Symbol("r", positive=True)
    sigma = pressure_law(pressure).subs(rho, r)
    radial = definite_integral(sigma * r, r, 0, eps)
    return sp.simplify(2 * sp.pi * radial)


def _weight(per_area: sp.Expr, pressure: str, what: str) -> sp.Expr:
    """per_area / edge factor, which must not depend on q (the pressure's amplitude times cos θ …)."""
    weight = sp.simplify(per_area / _edge_factor(pressure))
    if weight.has(q):
        raise DerivationError(f"{what} weight depends on q: {weight}")
    return weight


def force_density(pressure: str = "hertz") -> sp.Expr:
    """θ-integrand of F/(Nf): (3/2π) cos θ · Q_1(θ, k)  (the printed (1.2) omits the cos θ).

    Derived from the component of the elementary force opposite to the slip of C (−y):
    −dF_y/dA = f σ cos θ, times the area element q dq dθ.  Uniform pressure: (1/π) cos θ · Q_1.

    >>> force_density()                         # (3/2π) cos θ · Q_1
    -3*k*(k*sin(theta) - 1)*(k*sin(theta) + 1)*cos(theta)**2/4
    """
    pressure = pressure_name(pressure)
    fy = force_per_area(pressure) * eps**2 / (N * f)
    return _weight(fy, pressure, "force") * Q(1, pressure)


def transverse_force_density(pressure: str = "hertz") -> sp.Expr:
    """θ-integrand of the force component along the line IC (x): odd in θ, so it integrates to 0.

    >>> transverse_force_density()
    3*k*(k*sin(theta) - 1)*(k*sin(theta) + 1)*sin(theta)*cos(theta)/4
    """
    pressure = pressure_name(pressure)
    fx = _per_area(-elementary_force(pressure)[0])
    return sp.simplify(fx / _edge_factor(pressure)) * Q(1, pressure)


def moment_about_ic_density(pressure: str = "hertz") -> sp.Expr:
    """θ-integrand of M_h/(Nfε): (3/2π) Q_2(θ, k)  (uniform pressure: (1/π) Q_2).

    The moment about I of the element is |P − I| × (f σ dA) = ε q · f σ ε² q dq dθ.

    >>> moment_about_ic_density()               # (3/2π) Q_2
    -3*(k*sin(theta) - 1)*(k*sin(theta) + 1)*(-k**2*sin(theta)**2 + 4*k**2*cos(theta)**2 + 1)/16
    """
    pressure = pressure_name(pressure)
    dF = elementary_force(pressure)
    force_magnitude = sp.simplify(sp.sqrt(_per_area(dF[0]) ** 2 + _per_area(dF[1]) ** 2))
    return _weight(force_magnitude, pressure, "moment") * Q(2, pressure)


def moment_density(pressure: str = "hertz") -> sp.Expr:
    """θ-integrand of M/(Nfε), the moment about the contact centre C.

    The lever of the element about C is the z-component of (P − C) × dF, i.e.
    −(3/2π)(q² − k q cos θ) per unit sqrt(radicand) dq dθ, so the density is
    (3/2π)(Q_2 − k cos θ Q_1) (the sign makes M > 0 when it opposes ω); uniform pressure:
    (1/π)(Q_2 − k cos θ Q_1) = 2a³/(3π).

    >>> moment_density("uniform")               # 2a³/(3π)
    2*(-k**2*sin(theta)**2 + 1)**(3/2)/(3*pi)
    """
    pressure = pressure_name(pressure)
    dF = elementary_force(pressure)
    lever = sp.Matrix([x - h, y, 0]).cross(sp.Matrix([dF[0], dF[1], 0]))[2]
    per_area = -_per_area(lever) / eps
    coeff = sp.Poly(sp.expand(sp.simplify(per_area / _edge_factor(pressure))), q)
    # per_area/edge = c_1 q + c_0 (dA = ε² q dq dθ supplies one more power of q)
    c = {m[0]: co for m, co in zip(coeff.monoms(), coeff.coeffs())}
    if set(c) - {0, 1}:
        raise DerivationError(f"unexpected lever polynomial {coeff}")
    return sp.simplify(c.get(1, 0) * Q(2, pressure) + c.get(0, 0) * Q(1, pressure))


# ---------------------------------------------------------------- θ-integrals -------------------

def theta_integral(density: sp.Expr, pressure: str = "hertz") -> sp.Piecewise:
    """∫ density dθ over the directions from I that meet the contact, as a Piecewise in k.

    * k ≤ 1 (I inside the contact): every line through I meets the disk in one chord
      q ∈ [q−, q+] with q− ≤ 0 ≤ q+; the point with q < 0 is the point |q| on the ray θ + π,
      and each density is invariant under (q, θ) → (−q, θ + π), so θ ∈ [0, π] covers the disk once.
    * k > 1: the ray θ meets the disk iff |sin θ| ≤ 1/k, i.e. θ ∈ [−θ*, θ*]; both q± > 0.

    Hertz densities are polynomials in cos θ, sin θ (elementary integrals).  Uniform densities
    carry odd powers of a = sqrt(1 − k² sin²θ): see :func:`elliptic_theta_integral`.

    >>> theta_integral(sp.cos(theta)**2)
    Piecewise((pi/2, k <= 1), (asin(1/k) + sqrt(k**2 - 1)/k**2, True))
    """
    if pressure_name(pressure) == "uniform":
        return elliptic_theta_integral(density)
    inner = definite_integral(sp.expand(density), theta, 0, sp.pi)
    outer = definite_integral(sp.expand(density), theta, -theta_star(), theta_star())
    return sp.Piecewise((sp.factor(sp.simplify(inner)), k <= 1), (_tidy(outer), True))


def _in_half_chord(density: sp.Expr) -> sp.Expr:
    """The density with sqrt(1 − k² sin²θ) written as the symbol a (checked by substituting back)."""
    square = sp.expand(half_chord() ** 2)

    def is_power_of_a(e: sp.Expr) -> bool:
        return bool(e.is_Pow and e.exp.is_Rational and e.exp.q == 2 and sp.expand(e.base) == square)

    out = sp.expand(density.replace(is_power_of_a, lambda e: a ** (2 * e.exp)))
    if out.has(sp.sqrt(1 - k**2 * sp.sin(theta) ** 2)) or not is_zero(out.subs(a, half_chord()) - density):
        raise DerivationError(f"cannot write {density} in the half-chord a")
    return out


def reciprocal_modulus_substitution(density: sp.Expr) -> sp.Expr:
    """The k > 1 θ-integrand in φ, where sin φ = k sin θ (θ ∈ [−θ*, θ*] ↦ φ ∈ [−π/2, π/2]).

    Then sin θ = sin φ / k, cos θ = sqrt(1 − sin²φ/k²) (> 0), the half-chord a = sqrt(1 − sin²φ)
    = cos φ and dθ = cos φ dφ / (k cos θ) (checked by differentiating θ(φ) = asin(sin φ / k)):
    the integrand becomes R(sin²φ)/sqrt(1 − sin²φ/k²), elliptic with parameter 1/k² < 1.
    """
    cos_theta = sp.sqrt(1 - sp.sin(phi) ** 2 / k**2)
    jacobian = sp.cos(phi) / (k * cos_theta)
    if not is_zero(sp.diff(sp.asin(sp.sin(phi) / k), phi) - jacobian):
        raise DerivationError("dθ/dφ of θ = asin(sin φ / k) is not cos φ /(k cos θ)")
    dens = _in_half_chord(density)
    out = dens.subs({a: sp.cos(phi)}).subs({sp.cos(theta): cos_theta}).subs({sp.sin(theta): sp.sin(phi) / k})
    if out.has(theta):
        raise DerivationError(f"θ left in the substituted density {out}")
    return sp.simplify(out * jacobian)


def elliptic_theta_integral(density: sp.Expr) -> sp.Piecewise:
    """:func:`theta_integral` for densities R(sin²θ, k)·a^(2j+1), a = sqrt(1 − k² sin²θ).

    k ≤ 1: ∫_0^π with m = k² (Legendre's reduction, :func:`calculus.elliptic_antiderivative`);
    E(π|m) = 2E(m), F(π|m) = 2K(m).  k > 1: after :func:`reciprocal_modulus_substitution`,
    ∫_{−π/2}^{π/2} dφ with m = 1/k².  Each antiderivative is differentiated back.
    """
    m_in = k**2
    dens = _in_half_chord(density)
    if not is_zero(dens.subs(sp.cos(theta), -sp.cos(theta)) - dens):
        raise DerivationError(f"density not even in cos θ: {density}")
    G = elliptic_antiderivative(density, theta, m_in)
    inner = sp.simplify(G.subs(theta, sp.pi) - G.subs(theta, 0))
    outer_integrand = reciprocal_modulus_substitution(density)
    H = elliptic_antiderivative(outer_integrand, phi, 1 / k**2)
    outer = sp.simplify(H.subs(phi, sp.pi / 2) - H.subs(phi, -sp.pi / 2))
    return sp.Piecewise((_collect_ke(inner, m_in), k <= 1), (_collect_ke(outer, 1 / k**2), True))


def _collect_ke(expr: sp.Expr, m: sp.Expr) -> sp.Expr:
    """expr as A(k)·E(m) + B(k)·K(m), A and B factored rational functions of k."""
    E, K = sp.elliptic_e(m), sp.elliptic_k(m)
    expr = sp.expand(expr)
    A, B = expr.coeff(E), expr.coeff(K)
    if not is_zero(A * E + B * K - expr):
        raise DerivationError(f"{expr} is not A·E(m) + B·K(m)")
    return sp.factor(A) * E + sp.factor(B) * K


def _tidy(expr: sp.Expr) -> sp.Expr:
    """Collect a k > 1 result as A(k)·asin(1/k) + B(k)·sqrt(k² − 1) with A, B rational."""
    expr = sp.expand(sp.simplify(expr))
    s = sp.sqrt(k**2 - 1)
    expr = sp.collect(expr, [sp.asin(1 / k), s], evaluate=True)
    return expr


def force(pressure: str = "hertz") -> sp.Piecewise:
    """F/(Nf) as a Piecewise in k: the sliding friction force, eq. (1.3).

    >>> F = force()
    >>> F.args[0]                               # k ≤ 1: (3π/32) k (4 − k²)
    (-3*pi*k*(k - 2)*(k + 2)/32, k <= 1)
    >>> F.subs(k, sp.Rational(1, 2))
    45*pi/256
    """
    return _force(pressure_name(pressure))


def moment_about_ic(pressure: str = "hertz") -> sp.Piecewise:
    """M_h/(Nfε) as a Piecewise in k: the friction moment about the instantaneous centre.

    >>> moment_about_ic().args[0]
    (-3*pi*(k**4 - 8*k**2 - 8)/128, k <= 1)
    """
    return _moment_about_ic(pressure_name(pressure))


def moment(pressure: str = "hertz") -> sp.Piecewise:
    """M/(Nfε) as a Piecewise in k: the pivoting friction moment about the contact centre, eq. (1.5).

    >>> moment().args[0]
    (3*pi*(3*k**4 - 8*k**2 + 8)/128, k <= 1)
    """
    return _moment(pressure_name(pressure))


def transverse_force(pressure: str = "hertz") -> sp.Piecewise:
    """The force component along IC, per Nf: zero on both branches (symmetry, section 1).

    >>> transverse_force()
    0
    """
    return _transverse_force(pressure_name(pressure))


@stored
def _force(pressure: str) -> sp.Piecewise:
    return theta_integral(force_density(pressure), pressure)


@stored
def _moment_about_ic(pressure: str) -> sp.Piecewise:
    return theta_integral(moment_about_ic_density(pressure), pressure)


@stored
def _moment(pressure: str) -> sp.Piecewise:
    return theta_integral(moment_density(pressure), pressure)


@stored
def _transverse_force(pressure: str) -> sp.Piecewise:
    density = transverse_force_density(pressure)
    if pressure == "uniform":  # odd in θ about 0 and about π/2 ... integrated on a symmetric range
        if not is_zero(density.subs(theta, -theta) + density):
            raise DerivationError(f"transverse density not odd in θ: {density}")
        if not is_zero(density.subs(theta, sp.pi - theta) + density):
            raise DerivationError(f"transverse density not odd about π/2: {density}")
        return sp.Piecewise((sp.Integer(0), k <= 1), (sp.Integer(0), True))
    return theta_integral(density, pressure)


QUANTITIES = ("force", "moment", "moment_about_ic")


def quantity(name: str, pressure: str = "hertz") -> sp.Piecewise:
    """The Piecewise for ``name`` ∈ {"force", "moment", "moment_about_ic"}.

    >>> quantity("moment").subs(k, 0)
    3*pi/16
    """
    table = {"force": force, "moment": moment, "moment_about_ic": moment_about_ic}
    return table[choice("quantity", name, QUANTITIES)](pressure)


def branches(name: str, pressure: str = "hertz") -> tuple[sp.Expr, sp.Expr]:
    """(expression for k ≤ 1, expression for k > 1) of a quantity.

    >>> inner, outer = branches("force")
    >>> outer
    (3*k/16 + 3/(8*k))*sqrt(k**2 - 1) + (-3*k**3/16 + 3*k/4)*asin(1/k)
    >>> sp.simplify(inner.subs(k, 1) - outer.subs(k, 1))
    0
    """
    pw = quantity(name, pressure)
    return pw.args[0].expr, pw.args[1].expr


@stored
def asin_sqrt_parts(name: str) -> tuple[sp.Expr, sp.Expr]:
    """(A, B), rational in k, with the k > 1 branch of ``name`` = A(k)·asin(1/k) + B(k)·sqrt(k² − 1).

    Raises :class:`DerivationError` if the branch is not of that form or the parts do not rebuild it.

    >>> asin_sqrt_parts("force")
    (-3*k*(k - 2)*(k + 2)/16, 3*(k**2 + 2)/(16*k))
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
