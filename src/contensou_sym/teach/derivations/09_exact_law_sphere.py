# %% [markdown]
# # 9. The sphere under the exact law (1.3)/(1.5): the similarity reduction in float64
#
# For any law F(k), M(k) of k = v/(μu) the slip phase of (2.6) is du/dτ = −(5μ/3π) M(k),
# dv/dτ = −(7/3π) F(k).  Both rates are homogeneous of degree 0 in (u, v), so the reduction of
# section 7 applies to the exact law too: along an orbit everything is a function of k.

# %%

import contensou_sym.numeric as cn
from contensou_sym import asymptotics, reference, similarity
from contensou_sym.display import figure, show, verdicts
from contensou_sym.numeric import slip_models

du, dv = similarity.general_rates()
show("du/dtau =", du, ",  dv/dtau =", dv)
g = similarity.general_orbit_integrands()
show("alpha(k) = d ln u / d ln k =", g["alpha"])
show("beta(k) = -(dtau/d ln k)/u =", g["beta"])
show("alpha_0 =", g["alpha0"], ",  beta_0 =", g["beta0"])

# %% [markdown]
# With c(k) = ∫_0^k (α − α_0) dt/t and H(k) = ∫_0^k t^(α_0 − 1) e^(c) β dt:
#
#     u(k) = u_0 (k/k_0)^(α_0) e^(c(k) − c(k_0)),   time left at k = u_0 k_0^(−α_0) e^(−c(k_0)) H(k).
#
# Three places need care, and the float64 code (`numeric/similarity.py`) handles each exactly:
#
# * k → 0: α_0 = 5μ²M(0)/(7F'(0) − 5μ²M(0)) ≈ 5μ²/14, so the integrand of H decays only like
#   k^(α_0 − 1): H = k^(α_0)(β_0/α_0 + ∫_0^1 x^(α_0)(g(kx) − β_0)/x dx), the last integral by a
#   product Gauss rule for the weight x^(α_0) (the term β_0/α_0 ≈ 3π/(5μM(0)) is the pivot stage);
# * k = 1: F and M are only C² there (F‴ ~ (k − 1)^(−1/2)); on k > 1 the variable z = arccosh k
#   removes the branch point (sqrt(k² − 1) = sinh z, asin(1/k) = π/2 − atan(sinh z));
# * k → ∞: beyond k = cosh 40 the law is at its limits F(∞) = 1, kM → 1/5 to O(1/k), and the
#   piece is in closed form.

# %%
for mu, u0, v0 in ((0.05, 1.0, 1.0), (0.3, 1.0, 0.3), (1e-4, 1.0, 1e3), (1.0, 1e-3, 1e3)):
    ex, pa = cn.stop_time(mu, u0, v0), cn.stop_time(mu, u0, v0, law="pade")
    show(f"mu = {mu:g}, u0 = {u0:g}, v0 = {v0:g}: tau* exact law {ex:.15g}, Pade law {pa:.15g} "
          f"({100 * (pa / ex - 1):+.3f} %)")
ref = reference.stop_time(0.05, 1, 1, law="exact", dps=20)
show(f"float64 tau*(0.05, 1, 1) = {cn.stop_time(0.05, 1.0, 1.0)!r}; mpmath reference {ref}; "
      f"relative difference {float(abs(cn.stop_time(0.05, 1.0, 1.0) - ref) / ref):.1e}")

# %% [markdown]
# Small μ.  For any law τ* = 3πu_0/(5μM(0)) + 3πv_0/(7F(∞)) + μu_0 Ψ(k_0) + O(μ³u_0 …): the leading
# terms are those of the Padé law, Ψ is not.  For the exact law Ψ is elementary on k_0 ≤ 1 and
# Ψ = −(16/35) ln k_0 + B + O(1/k_0) at ∞ (generated into `numeric/_psi_generated.py`: the closed
# form, and a Chebyshev series in w = 1/(k_0 + sqrt(k_0² − 1)) beyond 1).

# %%
e = asymptotics.law_stop_time_terms("exact")
show("Psi(k0), k0 <= 1 =", e["Psi(k0), k0<=1"], "; log coefficient A =", e["log coefficient A"])
show("Psi(0.5), Psi(30) float64:", cn.psi([0.5, 30.0]))

# %% [markdown]
# The model a scene needs.  `numeric.slip_model(tol, mu_max)` returns the cheapest method whose
# τ* error against the exact law is ≤ tol for every μ ≤ mu_max and all u_0, v_0 (bounds from a
# dense (μ, k_0) sweep; cost a deterministic operation count):

# %%
for mu_max in (1e-3, 0.05, 1.0):
    row = []
    for tol in (1e-1, 1e-3, 1e-6, 1e-9, 1e-12):
        m = cn.slip_model(tol, mu_max)
        row.append(f"tol {tol:g}: {m.name} (bound {m.max_error:.1g}, {m.cost} ops)")
    show(f"mu_max = {mu_max:g}:", "; ".join(row))
show("candidates:", [(key, cost) for key, _n, _s, _t, cost in slip_models.candidates()])

verdicts("(2.6) under*")
figure("sphere_history")
