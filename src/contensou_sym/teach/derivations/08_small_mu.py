# %% [markdown]
# # 8. The small-μ asymptotics of the rolling sphere (the paper's last paragraph)
#
# The paper ends: "The analytical solution can be simplified considerably using the smallness of
# the dimensionless parameter μ = ε/R".  Here that is done, twice — by matched expansions of the
# ODE (2.6) and by expanding the exact ₂F₁ slip time of the similarity reduction — and the two are
# shown to agree; then the error of each order is measured against the exact solution.
#
# Variable: k = v/(μu), the section-1 k (distance of the instantaneous centre from the contact
# centre, in contact radii); k₀ = v₀/(μu₀); Z₀ = 15πk₀/16.  This step derives the expansion of
# the slip time in μ twice and measures the error of each order.

# %%
import mpmath as mp
import sympy as sp

from contensou_sym import asymptotics as A
from contensou_sym import similarity as S
from contensou_sym.display import figure, number, show, table, verdicts
from contensou_sym.symbols import mu, u_0, v_0

SUP, SUB = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻"), str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
t = A.time_along_orbit()
show("dτ/du =", t["dtau/du"], ",  dτ/dv =", t["dtau/dv"])
lf = A.law_form()
show("v̇ =", lf["c_v"], "F(k),  u̇ = μ ·", lf["c_u"], "M(k)")
of = A.orbit_functions()
show("d ln u/dp = μ²γ(k), γ =", of["gamma"],
     "; dτ/dp = −μuδ(k), δ =", of["delta"])

# %% [markdown]
# ## The three regions in time
#
# Slip stage (τ = O(1)): v falls linearly and u is frozen; its first correction is singular at
# τ₁ = 3πv₀/7, where v ~ μu: the inner layer.  The layer has a first integral (a Lambert-W
# solution).  After it, the pivot stage (τ = O(1/μ)): u falls linearly, $v ~ u**(14/(5*mu**2))$.

# %%
sl, la, pv, ma = A.slip_stage(), A.inner_layer(), A.pivot_stage(), A.matching()
show("slip stage: $v_a$ =", sl["v_a"], ", $v_b$ =", sl["v_b"], ", $u_2$ =", sl["u_2"])
show("layer: dK/dT =", la["dK/dT"], ", first integral", la["first_integral"])
show("pivot stage: du/dσ =", pv["du/dsigma"], ", v ∝ u to the power", pv["v exponent in u"])
show("matching: the layer's decay rate of ln v is that of the pivot stage,", ma["pivot decay rate of ln v"])

# %% [markdown]
# ## A uniformly valid composite (v as parameter)

# %%
for n in (0, 1):
    c = A.composite(n)
    show(f"order {n}: $u_c$ =", c["u"], ",  $tau_c$ =", c["tau"])

# %% [markdown]
# ## The slip time: the exact identity, the matched expansion and the exact expansion
#
# $tau_star/u_0 = mu*(Omega(0)/beta + Integral((k/k_0)**beta*(Omega(k) - Omega(0))/k, (k, 0, k_0)))$: the term Ω(0)/β is the pivot stage, the
# integral the slip stage and the layer.  Expanding in μ² at fixed k₀:

# %%
m3 = A.stop_time_matched(3)
e3 = A.stop_time_from_exact(3)
for j in (-1, 1, 3):
    show(f"μ{str(j).translate(SUP)}: matched", m3[j], "  exact", e3[j])
c = A.stop_time_coefficients()  # raises if they differ
show("agree: yes")
for n in (0, 1, 2):
    show(f"τ*{str(n).translate(SUB)} =", A.stop_time_asymptotic(n))

# %% [markdown]
# At fixed v₀/u₀ (k₀ = q₀/μ → ∞) logarithms of μ appear (ℓ = ln(1/μ)):

# %%
for key, val in A.fixed_ratio_gauges().items():
    mu_pow, ell_pow = (w.split("^")[1] for w in key.split())
    show(f"μ{mu_pow.translate(SUP)} ℓ{ell_pow.translate(SUP)}:", val)

# %% [markdown]
# ## The error of each order against the exact slip time (₂F₁ at 60 digits)

# %%
exact = sp.lambdify((mu, u_0, v_0), S.stop_time(), "mpmath")
orders = {n: sp.lambdify((mu, u_0, v_0), A.stop_time_asymptotic(n), "mpmath") for n in (0, 1, 2)}
rows = []
with mp.workdps(60):
    for label, v0f in (("k₀ = 1", lambda M: M), ("v₀/u₀ = 1", lambda M: mp.mpf(1))):
        for m_ in ("0.3", "0.1", "0.01", "1e-3", "1e-5"):
            M = mp.mpf(m_)
            ref = exact(M, 1, v0f(M))
            rows.append((label, number(M, 1), *(number(abs(orders[n](M, 1, v0f(M)) - ref) / ref, 3) for n in (0, 1, 2))))
table(("initial state", "μ", "order 0", "order 1", "order 2"), rows)

# %% [markdown]
# Where each approximation fails: μ not small (at μ = 0.3 order 0 is off by 2–4 %); the orders
# are uniform in k₀ ∈ [0, ∞) (each correction vanishes at k₀ = 0 and grows only like $log(k_0)**j$ next
# to 3πk₀/7), but at fixed v₀/u₀ each order loses a power of ln(1/μ); the composite trajectory's
# relative error in u grows near the stop, where u → 0 (its τ* is off by the order's error).
#
# ## The same under the exact law (1.3)/(1.5)

# %%
ex = A.exact_law_stop_time()
for law in ("pade", "exact"):
    r = ex[law]
    show(f"{law} law: pivot", r["pivot coefficient (of u0/mu)"], "u₀/μ, slip", r["slip coefficient (of v0)"],
         "v₀; Ψ(k₀ ≤ 1) =", r["Psi(k0), k0<=1"], "; Ψ′(0) =", r["Psi'(0)"],
         "; large-k₀ log coefficient", r["log coefficient A"])

# %% [markdown]
# Ψ for any k₀ (quadrature split at k = 1) and its large-k₀ form Ψ ≈ A ln k₀ + B.  The leading
# terms 16u₀/(5μ) + 3πv₀/7 = 3πu₀/(5μM(0)) + 3πv₀/(7F(∞)) are the same for both laws; the O(μu₀)
# term is not: it depends on the whole law on [0, k₀] — near k₀ = 0 on F″(0) and M′(0) (both 0 for
# the exact law, not for the Padé fits), and for large k₀ on F′(0), M(0), lim kM and the 1/k term of
# F at ∞ ((1.4) has F = 1 − 8/(3πk) + …, (1.3) has no 1/k term), which flips the sign of the
# logarithm.  At k₀ → 0 the slope ∂τ*/∂v₀ = 3π/7 + Ψ′(0) is 15π/14 (Padé) but 0 (exact law).

# %%
for law in ("pade", "exact"):
    A_, B = A.psi_large_k0(law)
    vals = [p for k0 in (0.1, 1, 5, 100) for p in (f", Ψ({k0}) =", number(A.psi(k0, law), 10))]
    show(f"{law}: A =", A_, ", B =", number(B, 15), *vals)

verdicts("section 2, small mu", "section 2, last paragraph*", "exact law (1.3)/(1.5)*", "numeric.stop_time_asymptotic*")
figure("stop_time_orders")
