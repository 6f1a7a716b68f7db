# %% [markdown]
# # 10. Beyond Hertz: uniform pressure, elliptic integrals, and the sliding–spinning disk
#
# A flat circular contact (coin, puck, curling stone) carries the uniform pressure σ = N/(πε²).
# The derivation of sections 1–3 runs unchanged with `pressure="uniform"`: the chord integrals are
# elementary, the θ-integrals become complete elliptic integrals K(m), E(m) (SymPy's convention:
# parameter m = k²), each reduced by Legendre's ansatz and differentiated back.  This step derives
# that law, its values, series and smoothness, the terminal ratio of a sliding–spinning disk, and
# compares it with the literature (Farkas et al. 2003, Weidman & Malhotra 2005).

# %%
import mpmath as mp
import sympy as sp

import contensou_sym.numeric as cn
from contensou_sym import contact, reference, uniform
from contensou_sym.display import number, show, verdicts

SUP = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
for name in contact.QUANTITIES:
    inner, outer = contact.branches(name, "uniform")
    show(f"{name}, k <= 1:", inner)
    show(f"{name}, k > 1:", outer)

# %% [markdown]
# For k > 1 the substitution sin φ = k sin θ maps the directions θ ∈ [−θ*, θ*] that meet the
# contact onto φ ∈ [−π/2, π/2] and the parameter onto 1/k².  Values, series and smoothness:

# %%
L = uniform.limits("uniform")
show("F′(0) =", L["dF0"], ", M(0) =", L["M0"], ", F(∞) =", L["F_inf"], ", lim kM =", L["kM_inf"])
show("F(1) =", L["F1"], ", M(1) =", L["M1"], ", $M_h(1)$ =", L["Mh1"])
show("F =", uniform.series_at_zero("force", 8), "+ …")
show("M =", uniform.series_at_infinity("moment", 6), "+ …  (w = 1/k)")
for name in contact.QUANTITIES:
    s = uniform.smoothness_at_one(name)
    show(f"{name}: C{str(s['continuous_derivatives']).translate(SUP)} at k = 1; the derivative of order {s['order']} ∼",
         s['log_coefficients'][0] * sp.log(sp.Abs(sp.Symbol("k") - 1)))

# %% [markdown]
# The disk: dv/dt = −fgF(k), dω/dt = −fgM(k)/(κ²a), so with k = v/(aω)
# $Derivative(k, t) = (f*g/(a*omega))*(k*M/kappa2 - F)$.  Its fixed point solves κ²F(k*) = k*M(k*).

# %%
show("dk/dt =", uniform.disk_rates()[2])
lo, hi = uniform.disk_thresholds("uniform")
show("k → ∞ at the stop for κ² ≤", lo, "; k → 0 at the stop for κ² ≥", hi)
kstar = uniform.disk_terminal_ratio(sp.Rational(1, 2), dps=30)
show("uniform disk (κ² = 1/2): k* =", number(kstar, 30), "(Farkas et al. 2003 print 0.653)")
show("float64:", number(cn.disk_terminal_ratio(0.5), 17))
with mp.workdps(35):
    show("reference quadrature, κ²F − kM at k*:",
         number(reference.force(kstar, 35, "uniform") / 2 - kstar * reference.moment(kstar, 35, "uniform"), 3))

# %% [markdown]
# The motion itself: with N = u + v (u = aω), σ = ln(N_0/N) and y = ln k both rates depend on k
# alone, so the time to the stop is a quadrature along the orbit (float64: `numeric.disk_motion`;
# mpmath: `uniform.disk_motion_reference`, integrating d ln u/dk = M/g in k directly).

# %%
psi_, H_ = uniform.disk_orbit_rates()
show("dx/dσ =", psi_, ";  $Derivative(s, sigma) = N*exp(-sigma)$ ·", H_)
m = cn.disk_motion(0.5, 1.0, 1.0, [0.25, 0.5, 1.0])
s_ref, _ = uniform.disk_motion_reference(sp.Rational(1, 2), 1, None, "uniform", dps=20, level=4)
show("stop time from v₀ = aω₀:", number(m.stop_time, 17), " reference:", number(s_ref, 20))
show("v(t), ω(t) at t = 0.25, 0.5, 1:", list(m.v), ";", list(m.omega))

# %% [markdown]
# Two-point Padé fits (the construction of `rational.two_point_pade`, fed this law's series) and
# the uniformly loaded annulus b ≤ ρ ≤ a (superposition of two disks), with κ² = (1 + β²)/2.

# %%
show("F ≈", uniform.two_point_pade("force", 1, 1), "; M ≈", uniform.two_point_pade("moment", 1, 1))
show("annulus thresholds (κ∞², κ₀²):", uniform.annulus_thresholds())
for beta in ("0", "0.5", "0.9"):
    show(f"annulus β = {beta}: k* =", number(uniform.annulus_terminal_ratio(beta, dps=20), 15))

verdicts("PRL*", "*Weidman*")
