"""The homogeneous sphere sliding, pivoting and rolling on a plane: eqs. (2.1)–(2.6).

Newton–Euler for a homogeneous sphere of radius R and mass m on the plane z = 0,

    J ω̇ = (−R e_z) × F + M_z e_z,      m r̈ = F,      J = 2/5 m R²,

with the friction force F of (1.4) opposite to the slip of the contact point and the pivoting
moment M_z of (1.6) opposite to the spin ω_z.  The derivation here builds every step from that
statement; nothing of the paper's section 2 is typed in (the printed forms live in
:mod:`contensou_sym.paper` and are compared there).  The results are exposed as plain named parts:

    contact_velocity()        (2.1)  (v_x, v_y) = (ẋ − Rω_y, ẏ + Rω_x)
    slip_polar()              (2.2)  v = |(v_x, v_y)|, cos α = v_x/v, sin α = v_y/v
    friction_force()          (2.3)  (F_x, F_y) = −F (cos α, sin α), F = 3πNfv/(8ε|ω_z| + 3πv)
    friction_torque()         (2.4)  torque about the centre: (R F_y, −R F_x, −M_z)
    newton_euler()            (2.5)  {ω̇_x, ω̇_y, ω̇_z, ẍ, ÿ} as functions of the velocities
    reduced_system()          (2.6)  d/dτ of (ω_x, ω_y, u, v, α), u = Rω_z, μ = ε/R, τ = 3πNf t/(2m)
    first_integrals()         α, ω_x and 7Rω_y + 5v (α = 0), each with its proof d/dτ = 0
    quadratures()             ω_y, ẋ, ẏ, x, y in terms of v(t) for α = 0

All functions are cached; SymPy time is spent once.
"""

from __future__ import annotations

from functools import lru_cache, wraps

import sympy as sp

from . import pade
from ..base.args import choice
from .calculus import DerivationError, is_zero
from .symbols import C_x, J, N, R, alpha, eps, f, k, m, mu, omega_x, omega_y, omega_z, tau, time, u, v, v_x, v_y, x0, xdot, y0, ydot

__all__ = [
    "inertia",
    "time_scale",
    "contact_velocity",
    "slip_polar",
    "friction_force",
    "pivot_moment",
    "friction_torque",
    "newton_euler",
    "slip_equations",
    "reduced_system",
    "first_integrals",
    "quadratures",
    "STATE",
]

#: The state of (2.6), in the paper's order.
STATE = (omega_x, omega_y, u, v, alpha)


def inertia() -> sp.Expr:
    """J = 2/5 m R², from ∫ (x² + y²) dm over the homogeneous ball (checked by integration).

    >>> inertia()
    2*R**2*m/5
    """
    r, th, ph = sp.symbols("r theta_s phi_s", nonnegative=True)
    density = m / (sp.Rational(4, 3) * sp.pi * R**3)
    # moment of inertia about the z axis in spherical coordinates: dist² = r² sin²θ
    integrand = density * (r * sp.sin(th)) ** 2 * r**2 * sp.sin(th)
    Jz = sp.integrate(integrand, (r, 0, R), (th, 0, sp.pi), (ph, 0, 2 * sp.pi))
    return sp.simplify(Jz)


def time_scale() -> sp.Expr:
    """dτ/dt = 3πNf/(2m): the paper's replacement t → τ (section 2, before (2.6)).

    >>> time_scale()
    3*pi*N*f/(2*m)
    """
    return 3 * sp.pi * N * f / (2 * m)


# ------------------------------------------------------------------ kinematics: (2.1), (2.2) ----

def _omega() -> sp.Matrix:
    return sp.Matrix([omega_x, omega_y, omega_z])


def _contact_arm() -> sp.Matrix:
    """From the centre of the sphere to the contact point: −R e_z."""
    return sp.Matrix([0, 0, -R])


@lru_cache(maxsize=None)
def contact_velocity() -> sp.Matrix:
    """Eq. (2.1): velocity of the material point at the contact, ṙ + ω × (−R e_z) = (ẋ − Rω_y, ẏ + Rω_x).

    >>> contact_velocity()
    Matrix([
    [-R*omega_y + xdot],
    [ R*omega_x + ydot]])
    """
    vel = sp.Matrix([xdot, ydot, 0]) + _omega().cross(_contact_arm())
    if vel[2] != 0:
        raise DerivationError(f"contact velocity has a normal component {vel[2]}")
    return vel[:2, 0]


def slip_polar() -> dict[sp.Symbol, sp.Expr]:
    """Eq. (2.2): v = sqrt(v_x² + v_y²) ≥ 0, cos α = v_x/v, sin α = v_y/v, as the map (v_x, v_y) = v(cos α, sin α).

    >>> slip_polar()
    {v_x: v*cos(alpha), v_y: v*sin(alpha)}
    """
    return {v_x: v * sp.cos(alpha), v_y: v * sp.sin(alpha)}


# ------------------------------------------------------------------ the friction law: (2.3), (2.4)

def _cancel_abs(expr: sp.Expr, sym: sp.Symbol) -> sp.Expr:
    """Cancel common factors |sym| after writing sym² as |sym|² (sym real)."""
    w = sp.Dummy("w", positive=True)
    tidy = sp.cancel(expr.subs(sp.Abs(sym), w).subs(sym**2, w**2))
    return sp.factor(tidy, deep=False).subs(w, sp.Abs(sym))


def _k_sphere() -> sp.Expr:
    """k = v/(ε|ω_z|): the argument of the friction law (section 1) for the sphere."""
    return v / (eps * sp.Abs(omega_z))


LAWS = ("pade", "general")


def _law_cached(func):
    """Cache ``func(law)`` per law, after checking ``law`` (so a list or a typo is a ValueError
    naming ``law``, not lru_cache's TypeError)."""
    cached = lru_cache(maxsize=None)(func)

    @wraps(func)
    def wrapper(law: str = "pade"):
        return cached(choice("law", law, LAWS))

    wrapper.cache_clear = cached.cache_clear
    return wrapper


@lru_cache(maxsize=None)
def _law(law: str) -> tuple[sp.Expr, sp.Expr]:
    """(F/(Nf), M/(Nfε)) as expressions in k: the Padé fits (1.4), (1.6), or undefined functions.

    ``law="general"`` gives F̂(k), M̂(k) (``sympy.Function``), for any law that, like Contensou's,
    depends on v and ω only through k = v/(ε|ω|); substitute contact.force()/moment() for (1.3)/(1.5).
    """
    if law == "pade":
        return pade.force_pade(), pade.moment_pade()
    if law == "general":
        return sp.Function("Fhat")(k), sp.Function("Mhat")(k)
    raise ValueError(f"law must be 'pade' or 'general', got {law!r}")


@_law_cached
def friction_force(law: str = "pade") -> sp.Matrix:
    """Eq. (2.3): (F_x, F_y) = −F (cos α, sin α) with F = N f · 3πk/(8 + 3πk) (1.4), k = v/(ε|ω_z|).

    F = 3πNfv/(8ε|ω_z| + 3πv).  The force opposes the slip of the contact point.

    >>> friction_force()[0]
    -3*pi*N*f*v*cos(alpha)/(8*epsilon*Abs(omega_z) + 3*pi*v)
    >>> friction_force("exact")
    Traceback (most recent call last):
        ...
    ValueError: law must be one of 'pade', 'general', got 'exact'
    """
    F = _cancel_abs(N * f * _law(law)[0].subs(k, _k_sphere()), omega_z)
    return -F * sp.Matrix([sp.cos(alpha), sp.sin(alpha)])


@_law_cached
def pivot_moment(law: str = "pade") -> sp.Expr:
    """The z-torque of friction on the sphere: −sign(ω_z) N f ε · 3π/(16 + 15πk) (1.6).

    = −3πNfε²ω_z/(16ε|ω_z| + 15πv): it opposes the spin.  The paper's (2.4) prints the
    magnitude-carrying quantity M_z = +3πNfε²ω_z/(16ε|ω_z| + 15πv) and puts the minus sign in (2.5).

    >>> pivot_moment()
    -3*pi*N*epsilon**2*f*omega_z/(16*epsilon*Abs(omega_z) + 15*pi*v)
    """
    M = N * f * eps * _law(law)[1].subs(k, _k_sphere())
    return sp.cancel(-sp.sign(omega_z) * M).subs(sp.sign(omega_z) * sp.Abs(omega_z), omega_z)


@_law_cached
def friction_torque(law: str = "pade") -> sp.Matrix:
    """Eq. (2.4): torque of the friction about the centre: (−R e_z) × (F_x, F_y, 0) + M_pivot e_z = (R F_y, −R F_x, M_pivot).

    >>> friction_torque()[1]
    3*pi*N*R*f*v*cos(alpha)/(8*epsilon*Abs(omega_z) + 3*pi*v)
    """
    F = friction_force(law)
    return _contact_arm().cross(sp.Matrix([F[0], F[1], 0])) + sp.Matrix([0, 0, pivot_moment(law)])


# ------------------------------------------------------------------ Newton–Euler: (2.5) ---------

@_law_cached
def newton_euler(law: str = "pade") -> dict[sp.Symbol, sp.Expr]:
    """Eq. (2.5): {ω̇_x, ω̇_y, ω̇_z, ẍ, ÿ} from J ω̇ = torque, m r̈ = F (keys: ω_x, ω_y, ω_z, ẋ, ẏ).

    J ω̇_x = R F_y,  J ω̇_y = −R F_x,  J ω̇_z = −M_z,  m ẍ = F_x,  m ÿ = F_y,
    with J = 2/5 mR² derived by :func:`inertia`; (2.1), (2.2) are substituted back so that
    the right-hand sides depend on the velocities only.

    >>> newton_euler()[omega_z]
    -15*pi*N*epsilon**2*f*omega_z/(2*R**2*m*(16*epsilon*Abs(omega_z) + 15*pi*v))
    """
    torque, F = friction_torque(law), friction_force(law)
    Jv = inertia()
    rates = {omega_x: torque[0] / Jv, omega_y: torque[1] / Jv, omega_z: torque[2] / Jv,
             xdot: F[0] / m, ydot: F[1] / m}
    return {key: _cancel_abs(sp.simplify(val), omega_z) for key, val in rates.items()}


def newton_euler_symbolic_J() -> dict[sp.Symbol, sp.Expr]:
    """(2.5) with J kept as a symbol, in the printed form J ω̇ = …, m r̈ = …: the 'forcing' vector."""
    torque, F = friction_torque(), friction_force()
    return {omega_x: torque[0], omega_y: torque[1], omega_z: torque[2], xdot: F[0], ydot: F[1]}


# ------------------------------------------------------------------ the change of variables: (2.6)

@_law_cached
def slip_equations(law: str = "pade") -> dict[str, sp.Expr]:
    """d/dt of (v_x, v_y), then of (v, α), from (2.1) and (2.5) (dimensional time t).

    v̇_x = ẍ − Rω̇_y,  v̇_y = ÿ + Rω̇_x;  v̇ = (v_x v̇_x + v_y v̇_y)/v,  α̇ = (v_x v̇_y − v_y v̇_x)/v².

    >>> slip_equations()["v"], slip_equations()["alpha"]
    (-21*pi*N*f*v/(2*m*(8*epsilon*Abs(omega_z) + 3*pi*v)), 0)
    """
    rates = newton_euler(law)
    vx_dot = rates[xdot] - R * rates[omega_y]
    vy_dot = rates[ydot] + R * rates[omega_x]
    # (2.1) is linear in the velocities: check that d/dt of it is what is used above
    cv = contact_velocity()
    if not is_zero(sp.diff(cv[0], xdot) - 1) or not is_zero(sp.diff(cv[0], omega_y) + R):
        raise DerivationError("(2.1) is not v_x = ẋ − Rω_y")
    pol = slip_polar()
    vx, vy = pol[v_x], pol[v_y]
    v_dot = sp.simplify((vx * vx_dot + vy * vy_dot) / v)
    alpha_dot = sp.simplify((vx * vy_dot - vy * vx_dot) / v**2)
    return {"v_x": vx_dot, "v_y": vy_dot, "v": v_dot, "alpha": alpha_dot}


def _to_paper_variables(expr: sp.Expr) -> sp.Expr:
    """ω_z = u/R, ε = μR, d/dt = (3πNf/(2m)) d/dτ, simplified with |u| kept."""
    expr = expr.subs({omega_z: u / R, eps: mu * R}) / time_scale()
    expr = expr.subs(sp.Abs(u / R), sp.Abs(u) / R)
    return _cancel_abs(sp.simplify(expr), u)


@_law_cached
def reduced_system(law: str = "pade") -> dict[sp.Symbol, sp.Expr]:
    """Eq. (2.6): d/dτ of (ω_x, ω_y, u, v, α), keyed by the state symbols :data:`STATE`.

    dω_x/dτ = −5v sin α/(R(8μ|u| + 3πv)),  dω_y/dτ = 5v cos α/(R(8μ|u| + 3πv)),
    du/dτ = −5μ²u/(16μ|u| + 15πv),  dv/dτ = −7v/(8μ|u| + 3πv),  dα/dτ = 0.

    >>> rhs = reduced_system()
    >>> rhs[u], rhs[v], rhs[alpha]
    (-5*mu**2*u/(16*mu*Abs(u) + 15*pi*v), -7*v/(8*mu*Abs(u) + 3*pi*v), 0)
    >>> reduced_system("general")[v]
    -7*Fhat(v/(mu*Abs(u)))/(3*pi)
    """
    rates = newton_euler(law)
    slip = slip_equations(law)
    out = {
        omega_x: rates[omega_x].subs(slip_polar()),
        omega_y: rates[omega_y].subs(slip_polar()),
        u: R * rates[omega_z],  # u = Rω_z
        v: slip["v"],
        alpha: slip["alpha"],
    }
    return {key: _to_paper_variables(val) for key, val in out.items()}


# ------------------------------------------------------------------ first integrals, quadratures

@lru_cache(maxsize=None)
def first_integrals() -> dict[str, tuple[sp.Expr, sp.Expr]]:
    """The claims after (2.6), each as (integral, its d/dτ along (2.6)); the derivative is 0.

    * ``"alpha"``: α itself (dα/dτ = 0: the slip keeps its direction);
    * ``"omega_x"``: ω_x, for α = 0;
    * ``"7R omega_y + 5v"``: 7Rω_y + 5v, for α = 0;
    * ``"omega_x - (5/(7R)) v sin(alpha)"``, ``"omega_y + (5/(7R)) v cos(alpha)"``: their forms for any α.

    >>> first_integrals()["7R omega_y + 5v"]               # (integral, its d/dτ)
    (7*R*omega_y + 5*v, 0)
    """
    rhs = reduced_system()

    def ddtau(expr: sp.Expr) -> sp.Expr:
        return sp.simplify(sum(sp.diff(expr, s) * rhs[s] for s in STATE))

    claims = {
        "alpha": (alpha, None),
        "omega_x": (omega_x, {alpha: 0}),
        "7R omega_y + 5v": (7 * R * omega_y + 5 * v, {alpha: 0}),
        "omega_x - (5/(7R)) v sin(alpha)": (omega_x - sp.Rational(5, 7) * v * sp.sin(alpha) / R, None),
        "omega_y + (5/(7R)) v cos(alpha)": (omega_y + sp.Rational(5, 7) * v * sp.cos(alpha) / R, None),
    }
    out = {}
    for name, (integral, at) in claims.items():
        d = ddtau(integral)
        out[name] = (integral, sp.simplify(d.subs(at)) if at else d)
    return out


@lru_cache(maxsize=None)
def quadratures() -> dict[str, sp.Expr]:
    """For α = 0: the remaining variables in terms of the slip speed v(t) (dimensional time t).

    From the first integrals 2Rω_y + 5ẋ = C_x (the combination 7Rω_y + 5v with v = ẋ − Rω_y) and
    ẏ + Rω_x = v_y = 0:

        ω_y = (C_x − 5v)/(7R),   ẋ = (C_x + 2v)/7,   x = x_0 + (1/7)∫(2v + C_x) dt,
        ẏ = −Rω_x,               y = y_0 − Rω_x t.

    Returned as expressions in the symbol v (for ẋ, ω_y) and ``Integral`` objects for x, y.

    >>> qd = quadratures()
    >>> qd["omega_y"], qd["xdot"], qd["y"]
    ((C_x - 5*v)/(7*R), C_x/7 + 2*v/7, -R*omega_x*t + y_0)
    """
    vf = sp.Function("v")(time)
    # solve (2.1) with v_x = v, v_y = 0 and the first integral 7Rω_y + 5v = C_x for ω_y, ẋ, ẏ
    cv = contact_velocity()
    sol = sp.solve([sp.Eq(cv[0], v), sp.Eq(cv[1], 0), sp.Eq(7 * R * omega_y + 5 * v, C_x)],
                   [omega_y, xdot, ydot], dict=True)[0]
    s = sp.Symbol("s", nonnegative=True)
    return {
        "omega_y": sp.simplify(sol[omega_y]),
        "xdot": sp.simplify(sol[xdot]),
        "ydot": sp.simplify(sol[ydot]),
        "x": x0 + sp.Integral(sol[xdot].subs(v, vf.subs(time, s)), (s, 0, time)),
        "y": y0 + sp.integrate(sol[ydot], (s, 0, time)),
    }


def quadrature_rates_check() -> dict[str, sp.Expr]:
    """Residuals (0 when right) of the quadratures against (2.5) and (2.6) with α = 0.

    * d/dt ẋ from the quadrature, (2/7) v̇, minus ẍ of (2.5);
    * ÿ of (2.5) with α = 0 (so ẏ is constant);
    * d/dt of ω_y from the quadrature minus ω̇_y of (2.5).
    """
    rates = {kk: vv.subs(alpha, 0) for kk, vv in newton_euler().items()}
    rates = {kk: vv.subs(slip_polar()) for kk, vv in rates.items()}
    vdot = slip_equations()["v"].subs(alpha, 0)
    qd = quadratures()
    return {
        "xddot": sp.simplify(sp.diff(qd["xdot"], v) * vdot - rates[xdot].subs(alpha, 0)),
        "yddot": sp.simplify(rates[ydot].subs(alpha, 0)),
        "omega_y dot": sp.simplify(sp.diff(qd["omega_y"], v) * vdot - rates[omega_y].subs(alpha, 0)),
    }
