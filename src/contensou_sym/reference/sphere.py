"""The rolling sphere of section 2 from first principles: τ*, (u, v)(τ) and the slip distance, both laws."""

from __future__ import annotations

from mpmath import mp, mpf

from .collocation import EXACT_DIGITS, MAX_EXTRA_DIGITS, exact_point, exact_stop
from .errors import QuadratureError
from .inputs import check_dps, check_law, parse_nonneg, scalar, show
from .pade_slip import slip_solution

__all__ = ["sphere_stop_time", "sphere_trajectory", "sphere_slip_distance", "stop_time", "trajectory",
           "slip_distance"]

_SPHERE_GUARD = 12


def _sphere_values(mu, u0, v0) -> list:
    """mu, u0, v0 parsed at the working precision (call inside ``mp.workdps``)."""
    out = [parse_nonneg("mu", mu, positive=True), parse_nonneg("u0", u0), parse_nonneg("v0", v0)]
    if out[0] > 1:
        raise ValueError(f"mu must be at most 1 (μ = ε/R), got {show(mu)}")
    return out


def sphere_stop_time(mu: object, u0: object, v0: object, law: str = "exact", dps: int = 30,
                     ball: bool = False):
    """τ* from (u_0, v_0): the time at which u and v vanish (mpmath, first principles).

    ``law="exact"``: the sphere under the exact law (1.3)/(1.5), F and M by the θ-quadrature of
    the model and the slip by Gauss–Legendre collocation (see the notes); ``law="pade"``: the
    system (2.6) with the Padé fits (1.4)/(1.6), by Taylor series.  ``mu`` ∈ (0, 1], ``u0``,
    ``v0`` ≥ 0: floats are taken exactly (as binary64 values), decimal strings exactly to the
    working precision.

    ``ball=True``: an Arb ball (``flint.arb``) that provably contains τ*, of relative radius
    ≤ 10^−(dps−3) (:mod:`.stop_time_balls`: the orbit integral of (2.6), its singular end by series
    with Cauchy's bound, the rest by Arb's quadrature).  Only for ``law="pade"``: for the exact law
    there is no enclosure yet, and QuadratureError is raised rather than an unproved ball returned.
    """
    law, dps = check_law(law), check_dps(dps)
    if not isinstance(ball, bool):
        raise ValueError(f"ball must be True or False, got {show(ball)}")
    if ball:
        with mp.workdps(dps + _SPHERE_GUARD):
            _sphere_values(mu, u0, v0)
        if law == "exact":
            raise QuadratureError("no rigorous enclosure of the exact-law slip time: ball=True needs law='pade'")
        from .stop_time_balls import pade_stop_time_ball

        return pade_stop_time_ball(scalar(mu), scalar(u0), scalar(v0), dps)
    with mp.workdps(dps + _SPHERE_GUARD):
        m_, u_, v_ = _sphere_values(mu, u0, v0)
        if law == "exact":
            out = exact_stop(m_, u_, v_, dps + EXACT_DIGITS)
        elif u_ == 0 or v_ == 0:
            out = 3 * mp.pi * v_ / 7 if u_ == 0 else 16 * u_ / (5 * m_)
        else:
            out = slip_solution(m_, u_, v_, dps + _SPHERE_GUARD).stop
    with mp.workdps(dps):
        return +out


def sphere_trajectory(mu: object, u0: object, v0: object, tau: object, law: str = "exact",
                      dps: int = 30) -> tuple:
    """(u, v) at time τ from (u_0, v_0); (0, 0) for τ ≥ τ*.

    ``law`` as in :func:`sphere_stop_time`.  For the exact law the end of slip, where
    v ~ (τ* − τ)^(14/(5μ²)) may be astronomically small, is resolved by recomputing with as many
    more digits as its conditioning costs (ArithmeticError if that would take more than dps + 92 digits).
    """
    law, dps = check_law(law), check_dps(dps)
    with mp.workdps(dps + _SPHERE_GUARD):
        m_, u_, v_ = _sphere_values(mu, u0, v0)
        t_ = parse_nonneg("tau", tau)
        if law == "pade":
            if u_ == 0 or v_ == 0:
                u = max(u_ - 5 * m_ * t_ / 16, 0) if u_ > 0 else mp.zero
                v = max(v_ - 7 * t_ / (3 * mp.pi), 0) if v_ > 0 and u_ == 0 else mp.zero
            else:
                s = slip_solution(m_, u_, v_, dps + _SPHERE_GUARD)
                u, v = (mp.zero, mp.zero) if t_ >= s.stop else s.at_time(t_)[:2]
            with mp.workdps(dps):
                return +u, +v
    extra = 0
    while True:
        with mp.workdps(dps + _SPHERE_GUARD + extra):
            m_, u_, v_ = _sphere_values(mu, u0, v0)
            t_ = parse_nonneg("tau", tau)
            u, v, cost = exact_point(m_, u_, v_, t_, dps + EXACT_DIGITS + extra)
        if cost is None:            # τ within the working precision of τ*
            new = extra + 15
        elif cost <= extra + 6:      # the result has ≥ dps + 2 correct digits
            break
        else:
            new = max(int(mp.ceil(cost)) - 2, extra + 5)
        if new > MAX_EXTRA_DIGITS:
            raise ArithmeticError(f"tau is too close to the end of slip τ*: the point needs more than "
                                  f"{dps + MAX_EXTRA_DIGITS} digits")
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
        check_law(law)
        raise ValueError("law must be 'pade' for sphere_slip_distance (the exact law's slip distance is "
                         "not offered here: integrate v of sphere_trajectory)")
    dps = check_dps(dps)
    with mp.workdps(dps + _SPHERE_GUARD):
        m_, u_, v_ = _sphere_values(mu, u0, v0)
        t_ = parse_nonneg("tau", tau)
        if u_ == 0 or v_ == 0:
            nu = 7 / (3 * mp.pi)
            t = min(t_, v_ / nu)
            out = v_ * t - nu * t**2 / 2 if u_ == 0 else mp.zero
        else:
            s = slip_solution(m_, u_, v_, dps + _SPHERE_GUARD)
            out = s.distance if t_ >= s.stop else s.at_time(t_)[2]
    with mp.workdps(dps):
        return +out


#: The names of the design (``reference.stop_time``, ``reference.trajectory``, ``reference.slip_distance``).
stop_time = sphere_stop_time
trajectory = sphere_trajectory
slip_distance = sphere_slip_distance
