# %% [markdown]
# # 10. Beyond Hertz: uniform pressure, elliptic integrals, and the sliding–spinning disk
#
# A flat circular contact (coin, puck, curling stone) carries the uniform pressure $sigma = N/(pi*eps**2)$.
# The derivation of sections 1–3 runs unchanged with `pressure="uniform"`: the chord integrals are
# elementary, the θ-integrals become complete elliptic integrals $K(m)$, $E(m)$ (SymPy's convention:
# parameter $m = k**2$), each reduced by Legendre's ansatz and differentiated back.  This step derives
# that law, its values, series and smoothness, the terminal ratio of a sliding–spinning disk, and
# compares it with the literature (Farkas et al. 2003, Weidman & Malhotra 2005).

# %%
import mpmath as mp
import sympy as sp

import contensou_sym.numeric as cn
from contensou_sym import contact, reference, uniform
from contensou_sym.display import number, show, verdicts

SUP = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
LETTER = {"force": "$F$", "moment": "$M$", "moment_about_ic": "$M_h$"}
for name in contact.QUANTITIES:
    inner, outer = contact.branches(name, "uniform")
    show(LETTER[name], "for $k <= 1$:", inner)
    show(LETTER[name], "for $k > 1$:", outer)

# %% [markdown]
# For $k > 1$ the substitution $sin(phi) = k*sin(theta)$ maps the directions $-theta_star <= theta <= theta_star$
# that meet the contact onto $-pi/2 <= phi <= pi/2$ and the parameter onto $1/k**2$.  Values, series and smoothness:

# %%
L = uniform.limits("uniform")
show("$F'(0)$ =", L["dF0"], ", $M(0)$ =", L["M0"], ", $F(oo)$ =", L["F_inf"], ", $Limit(k*M, k, oo)$ =", L["kM_inf"])
show("$F(1)$ =", L["F1"], ", $M(1)$ =", L["M1"], ", $M_h(1)$ =", L["Mh1"])
show("$F$ =", uniform.series_at_zero("force", 8), "+ …")
show("$M$ =", uniform.series_at_infinity("moment", 6), "+ …  ($w = 1/k$)")
for name in contact.QUANTITIES:
    s = uniform.smoothness_at_one(name)
    show(LETTER[name], f": C{str(s['continuous_derivatives']).translate(SUP)} at $k = 1$; the derivative of order "
         f"{s['order']} ∼", s['log_coefficients'][0] * sp.log(sp.Abs(sp.Symbol("k") - 1)))

# %% [markdown]
# The disk: $Derivative(v, t) = -f*g*F(k)$, $Derivative(omega, t) = -f*g*M(k)/(kappa2*a)$, so with
# $k = v/(a*omega)$: $Derivative(k, t) = (f*g/(a*omega))*(k*M/kappa2 - F)$.  Its fixed point $k_star$ solves
# $kappa2*F(k_star) = k_star*M(k_star)$.

# %%
show("$Derivative(k, t)$ =", uniform.disk_rates()[2])
lo, hi = uniform.disk_thresholds("uniform")
show("$k -> oo$ at the stop for $kappa2 <=$", lo, "; $k -> 0$ at the stop for $kappa2 >=$", hi)
kstar = uniform.disk_terminal_ratio(sp.Rational(1, 2), dps=30)
show("uniform disk ($kappa2 = 1/2$): $k_star$ =", number(kstar, 20), "(Farkas et al. 2003 print 0.653)")
show("float64:", number(cn.disk_terminal_ratio(0.5), 17))
with mp.workdps(35):
    show("reference quadrature, $kappa2*F - k*M$ at $k_star$:",
         number(reference.force(kstar, 35, "uniform") / 2 - kstar * reference.moment(kstar, 35, "uniform"), 3))

# %% [markdown]
# The motion itself: with $N = u + v$ ($u = a*omega$), $sigma = log(N_0/N)$ and $y = log(k)$ both rates
# depend on $k$ alone, so the time to the stop is a quadrature along the orbit (float64: `numeric.disk_motion`;
# mpmath: `uniform.disk_motion_reference`, integrating $Derivative(log(u), k) = M/g$ in $k$ directly).

# %%
psi_, H_ = uniform.disk_orbit_rates()
show("$Derivative(x, sigma)$ =", psi_, ";  $Derivative(s, sigma) = N*exp(-sigma)$ ·", H_)
m = cn.disk_motion(0.5, 1.0, 1.0, [0.25, 0.5, 1.0])
s_ref, _ = uniform.disk_motion_reference(sp.Rational(1, 2), 1, None, "uniform", dps=20, level=4)
show("stop time from $v_0 = a*omega_0$:", number(m.stop_time, 17), "; reference:", number(s_ref, 20))
show("$v(t)$, $omega(t)$ at $t$ = 0.25, 0.5, 1:", list(m.v), ";", list(m.omega))

# %% [markdown]
# Two-point Padé fits (the construction of `rational.two_point_pade`, fed this law's series) and
# the uniformly loaded annulus $b <= rho <= a$ (superposition of two disks), with $kappa2 = (1 + beta**2)/2$.

# %%
show("$F$ ≈", uniform.two_point_pade("force", 1, 1), "; $M$ ≈", uniform.two_point_pade("moment", 1, 1))
show("annulus thresholds of $kappa2$ (where $k -> oo$, where $k -> 0$ at the stop):", uniform.annulus_thresholds())
for beta in ("0", "0.5", "0.9"):
    show(f"annulus $beta = {beta}$: $k_star$ =", number(uniform.annulus_terminal_ratio(beta, dps=20), 15))

verdicts("PRL*", "*Weidman*")
