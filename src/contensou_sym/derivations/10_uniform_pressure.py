# %% [markdown]
# # 10. Beyond Hertz: uniform pressure, elliptic integrals, and the sliding–spinning disk
#
# A flat circular contact (coin, puck, curling stone) carries the uniform pressure σ = N/(πε²).
# The derivation of sections 1–3 runs unchanged with `pressure="uniform"`: the chord integrals are
# elementary, the θ-integrals become complete elliptic integrals K(m), E(m) (SymPy's convention:
# parameter m = k²), each reduced by Legendre's ansatz and differentiated back.

# %%
import mpmath as mp
import sympy as sp

import contensou_sym.numeric as cn
from contensou_sym import contact, reference, uniform
from contensou_sym.display import show, verdicts

for name in contact.QUANTITIES:
    inner, outer = contact.branches(name, "uniform")
    show(f"{name}, k <= 1:", inner)
    show(f"{name}, k > 1:", outer)

# %% [markdown]
# For k > 1 the substitution sin φ = k sin θ maps the directions θ ∈ [−θ*, θ*] that meet the
# contact onto φ ∈ [−π/2, π/2] and the parameter onto 1/k².  Values, series and smoothness:

# %%
L = uniform.limits("uniform")
show("F'(0) =", L["dF0"], ", M(0) =", L["M0"], ", F(inf) =", L["F_inf"], ", lim kM =", L["kM_inf"])
show("F(1) =", L["F1"], ", M(1) =", L["M1"], ", M_h(1) =", L["Mh1"])
show("F =", uniform.series_at_zero("force", 8), "+ ...")
show("M =", uniform.series_at_infinity("moment", 6), "+ ...  (w = 1/k)")
for name in contact.QUANTITIES:
    s = uniform.smoothness_at_one(name)
    show(f"{name}: C^{s['continuous_derivatives']} at k = 1; d^{s['order']}/dk^{s['order']} ~ "
          f"{s['log_coefficients'][0]} ln|k - 1|")

# %% [markdown]
# The disk: dv/dt = −fgF(k), dω/dt = −fgM(k)/(κ²a), so with k = v/(aω)
# dk/dt = (fg/(aω))(kM/κ² − F).  Its fixed point solves κ²F(k*) = k*M(k*).

# %%
show("dk/dt =", uniform.disk_rates()[2])
lo, hi = uniform.disk_thresholds("uniform")
show("spinning stops first for kappa^2 <=", lo, "; sliding stops first for kappa^2 >=", hi)
kstar = uniform.disk_terminal_ratio(sp.Rational(1, 2), dps=30)
show("uniform disk (kappa^2 = 1/2): k* =", mp.nstr(kstar, 30), "(Farkas et al. 2003 print 0.653)")
show("float64:", repr(cn.disk_terminal_ratio(0.5)))
with mp.workdps(35):
    show("reference quadrature, kappa^2 F - k M at k*:",
          mp.nstr(reference.force(kstar, 35, "uniform") / 2 - kstar * reference.moment(kstar, 35, "uniform"), 3))

verdicts("PRL*")
