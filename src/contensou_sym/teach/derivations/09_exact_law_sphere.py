# %% [markdown]
# # 9. The sphere under the exact law (1.3)/(1.5): the similarity reduction in float64
#
# For any law F(k), M(k) of k = v/(μu) the slip phase of (2.6) is du/dτ = −(5μ/3π) M(k),
# dv/dτ = −(7/3π) F(k).  Both rates are homogeneous of degree 0 in (u, v), so the reduction of
# section 7 applies to the exact law too: along an orbit everything is a function of k.  This step
# reduces the slip phase to quadratures in k, evaluates them in float64 against the mpmath
# reference, and chooses the cheapest slip model for a given tolerance.

# %%

import contensou_sym.numeric as cn
from contensou_sym import asymptotics, reference, similarity
from contensou_sym.display import figure, number, show, table, verdicts
from contensou_sym.numeric import slip_models

du, dv = similarity.general_rates()
show("du/dτ =", du, ",  dv/dτ =", dv)
g = similarity.general_orbit_integrands()
show("α(k) = d ln u / d ln k =", g["alpha"])
show("β(k) = −(dτ/d ln k)/u =", g["beta"])
show("$alpha_0$ =", g["alpha0"], ",  $beta_0$ =", g["beta0"])

# %% [markdown]
# With $c(k) = Integral((alpha(t) - alpha_0)/t, (t, 0, k))$ and $H(k) = Integral(t**(alpha_0 - 1)*exp(c(t))*beta(t), (t, 0, k))$:
#
# $$ u(k) = u_0*(k/k_0)**alpha_0*exp(c(k) - c(k_0)) $$
#
# and the time left at k is $u_0*k_0**(-alpha_0)*exp(-c(k_0))*H(k)$.
#
# Three places need care, and the float64 code (`numeric/similarity.py`) handles each exactly:
#
# * k → 0: $alpha_0 = 5*mu**2*M(0)/(7*F'(0) - 5*mu**2*M(0))$ ≈ 5μ²/14, so the integrand of H decays only like
#   $k**(alpha_0 - 1)$: $H = k**alpha_0*(beta_0/alpha_0 + Integral(x**alpha_0*(g(k*x) - beta_0)/x, (x, 0, 1)))$, the last integral by a
#   product Gauss rule for the weight $x**alpha_0$ (the term $beta_0/alpha_0$ ≈ 3π/(5μM(0)) is the pivot stage);
# * k = 1: F and M are only C² there (F‴ ∼ $(k - 1)**(-1/2)$); on k > 1 the variable z = arccosh k
#   removes the branch point ($sqrt(k**2 - 1) = sinh(z)$, $asin(1/k) = pi/2 - atan(sinh(z))$);
# * k → ∞: beyond k = cosh 40 the law is at its limits F(∞) = 1, kM → 1/5 to O(1/k), and the
#   piece is in closed form.

# %%
rows = []
for mu, u0, v0 in ((0.05, 1.0, 1.0), (0.3, 1.0, 0.3), (1e-4, 1.0, 1e3), (1.0, 1e-3, 1e3)):
    ex, pa = cn.stop_time(mu, u0, v0), cn.stop_time(mu, u0, v0, law="pade")
    rows.append((number(mu, 3), number(u0, 3), number(v0, 3), number(ex, 15), number(pa, 15), f"{100 * (pa / ex - 1):+.3f} %"))
table(("μ", "u₀", "v₀", "τ*, exact law", "τ*, Padé law", "Padé − exact"), rows)
ref = reference.stop_time(0.05, 1, 1, law="exact", dps=20)
show("float64 τ*(0.05, 1, 1) =", number(cn.stop_time(0.05, 1.0, 1.0), 17), "; mpmath reference", number(ref, 20),
     "; relative difference", number(float(abs(cn.stop_time(0.05, 1.0, 1.0) - ref) / ref), 2))

# %% [markdown]
# Small μ.  For any law $tau_star = 3*pi*u_0/(5*mu*M(0)) + 3*pi*v_0/(7*F(oo)) + mu*u_0*Psi(k_0)$ + O(μ³u₀ …): the leading
# terms are those of the Padé law, Ψ is not.  For the exact law Ψ is elementary on k₀ ≤ 1 and
# $Psi = -(16/35)*log(k_0) + B + O(1/k_0)$ at ∞ (generated into `numeric/_psi_generated.py`: the closed
# form, and a Chebyshev series in $w = 1/(k_0 + sqrt(k_0**2 - 1))$ beyond 1).

# %%
e = asymptotics.law_stop_time_terms("exact")
show("Ψ(k₀), k₀ ≤ 1 =", e["Psi(k0), k0<=1"], "; log coefficient A =", e["log coefficient A"])
show("Ψ(0.5), Ψ(30) in float64:", *[number(x, 15) for x in cn.psi([0.5, 30.0])])

# %% [markdown]
# The model a scene needs.  `numeric.slip_model(tol, mu_max)` returns the cheapest method whose
# τ* error against the exact law is ≤ tol for every μ ≤ mu_max and all u_0, v_0 (bounds from a
# dense (μ, k_0) sweep; cost a deterministic operation count):

# %%
TOLS = (1e-1, 1e-3, 1e-6, 1e-9, 1e-12)
rows = []
for mu_max in (1e-3, 0.05, 1.0):
    row = [number(mu_max, 3)]
    for tol in TOLS:
        m = cn.slip_model(tol, mu_max)
        row.append(f"{m.name} (bound {m.max_error:.1g}, {m.cost} ops)")
    rows.append(row)
table(("μ_max", *(f"tol {t:g}" for t in TOLS)), rows)
table(("candidate", "cost (operations)"), [(key, cost) for key, _n, _s, _t, cost in slip_models.candidates()])

verdicts("(2.6) under*")
figure("sphere_history")
