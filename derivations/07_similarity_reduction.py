# %% [markdown]
# # 7. The similarity reduction: exact orbits, exact slip time, (2.7)–(2.8)
#
# For u = Rω_z > 0 the pair (u, v) obeys du/dτ = −5μ²u/(16μu + 15πv), dv/dτ = −7v/(8μu + 3πv):
# right-hand sides homogeneous of degree 0, so (u, v, τ) → (λu, λv, λτ) is a symmetry.  In the
# canonical coordinates q = v/u, p = ln v the variables separate.

# %%
import sympy as sp

from contensou_sym import similarity
from contensou_sym.numeric import sphere as ns

print("rates:", sp.latex(similarity.planar_rates()))
print("scaling residuals:", similarity.scaling_residuals())
print("dp/dq =", sp.latex(similarity.canonical_equation()))
c = similarity.orbit_constants()
print("a =", sp.latex(c["a"]), ", b =", sp.latex(c["b"]), ", n_q =", sp.latex(c["n_q"]), ", n_b =", sp.latex(c["n_b"]))
u_q, v_q = similarity.orbit()
print("orbit: v(q) =", sp.latex(v_q))

# %% [markdown]
# The slip time.  Along the orbit dτ/dq = −u(q)P(q)/(q(a + bq)), P = (16μ + 15πq)(8μ + 3πq);
# reducing the three terms of P to one integral by d/dt[t^(s+j)(a+bt)^(n_b)] and Pfaff's
# transformation gives, with q = v/u, s = 5μ²/(14 − 5μ²), e = μ²/(7 − μ²),
#
#     τ* = u [T0 + T1 q + K(₂F₁(1, e; 1+s; −bq/a) − 1)].
#
# It is checked by the slip-time equation u̇ ∂τ*/∂u + v̇ ∂τ*/∂v = −1 with τ*(u, 0) = 16u/(5μ)
# (F' eliminated with the first-order form of the hypergeometric equation).

# %%
parts = similarity.stop_time_parts()
print("T0 =", sp.latex(parts["T0"]), ", T1 =", sp.latex(parts["T1"]), ", K =", sp.latex(parts["K"]))
print("F =", sp.latex(parts["F"]))
print("PDE and boundary residuals:", similarity.stop_time_rate_residual())
print("term-by-term identity residual:", similarity.hypergeometric_identity_residual())
print("limits:", {k: sp.latex(v) for k, v in similarity.axis_limits().items()})

# %% [markdown]
# Near the axes: at v0 = 0 the bracket is analytic in q (τ* = 16u0/(5μ) + O(v0)); at u0 = 0,
# τ* = 3πv0/7 + 8u0/μ + O(u0^(1+e) v0^(−e)): continuous with a finite first derivative, but not
# twice differentiable in u0 (e non-integer).

# %%
for u0 in (1e-2, 1e-4, 1e-6, 1e-8):
    print(f"u0 = {u0:g}:  (τ* − 3πv0/7)/u0 = {(ns.stop_time(0.3, u0, 1.0, law='pade') - 3 * 3.141592653589793 / 7) / u0:.10f}"
          f"   (8/μ = {8 / 0.3:.10f})")

# %% [markdown]
# (2.7)–(2.8): dβ = dτ/((16μu + 15πv)(8μu + 3πv)) gives a homogeneous quadratic right-hand side.
# Its ray solutions u = A/β, v = B/β, and the approach to the origin.

# %%
h = similarity.homogeneous_system()
print("(2.7):", sp.latex(h["du/dbeta"]), ",", sp.latex(h["dv/dbeta"]))
print("(2.8) integrand:", sp.latex(h["dtau/dbeta"]))
for A, B in similarity.ray_solutions():
    print("ray: A =", sp.latex(A), ", B =", sp.latex(B))
for k_, val in similarity.end_of_slip().items():
    print(k_, "=", sp.latex(val))

# %% [markdown]
# The same reduction under the exact law (1.3)/(1.5): the rates depend on k = v/(μu) only.

# %%
print("general rates:", sp.latex(similarity.general_rates()))
g = similarity.general_orbit_integrands()
print("alpha(k) =", sp.latex(g["alpha"]), ",  beta(k) =", sp.latex(g["beta"]))
