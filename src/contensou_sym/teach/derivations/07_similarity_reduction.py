# %% [markdown]
# # 7. The similarity reduction: exact orbits, exact slip time, (2.7)–(2.8)
#
# For u = Rω_z > 0 the pair (u, v) obeys du/dτ = −5μ²u/(16μu + 15πv), dv/dτ = −7v/(8μu + 3πv):
# right-hand sides homogeneous of degree 0, so (u, v, τ) → (λu, λv, λτ) is a symmetry.  In the
# canonical coordinates q = v/u, p = ln v the variables separate.

# %%

from contensou_sym import similarity
from contensou_sym.display import figure, number, show, table, verdicts
from contensou_sym.numeric import sphere as ns

show("rates:", similarity.planar_rates())
show("scaling residuals:", similarity.scaling_residuals())
show("dp/dq =", similarity.canonical_equation())
c = similarity.orbit_constants()
show("a =", c["a"], ", b =", c["b"], ", $n_q$ =", c["n_q"], ", $n_b$ =", c["n_b"])
u_q, v_q = similarity.orbit()
show("orbit: v(q) =", v_q)

# %% [markdown]
# The slip time.  Along the orbit dτ/dq = −u(q)P(q)/(q(a + bq)), P = (16μ + 15πq)(8μ + 3πq);
# reducing the three terms of P to one integral by $Derivative(t**(s + j)*(a + b*t)**n_b, t)$ and Pfaff's
# transformation gives, with q = v/u, s = 5μ²/(14 − 5μ²), e = μ²/(7 − μ²),
#
# $$ tau_star = u*(T_0 + T_1*q + K*(hyper((1, e), (1 + s,), -b*q/a) - 1)) $$
#
# It is checked by the slip-time equation u̇ ∂τ*/∂u + v̇ ∂τ*/∂v = −1 with τ*(u, 0) = 16u/(5μ)
# (F' eliminated with the first-order form of the hypergeometric equation).

# %%
parts = similarity.stop_time_parts()
show("$T_0$ =", parts["T0"], ", $T_1$ =", parts["T1"], ", K =", parts["K"])
show("F =", parts["F"])
show("PDE and boundary residuals:", similarity.stop_time_rate_residual())
show("term-by-term identity residual:", similarity.hypergeometric_identity_residual())
table(("limit", "value"), [(name.replace("_", " ").replace("v0", "v₀").replace("u0", "u₀"), value)
                           for name, value in similarity.axis_limits().items()])

# %% [markdown]
# Near the axes: at v₀ = 0 the bracket is analytic in q (τ* = 16u₀/(5μ) + O(v₀)); at u₀ = 0,
# $tau_star = 3*pi*v_0/7 + 8*u_0/mu + O(u_0**(1 + e)*v_0**(-e))$: continuous with a finite first derivative, but not
# twice differentiable in u₀ (e non-integer).

# %%
for u0 in (1e-2, 1e-4, 1e-6, 1e-8):
    show("u₀ =", u0, ": $(tau_star - 3*pi*v_0/7)/u_0$ =",
         number((ns.stop_time(0.3, u0, 1.0, law='pade') - 3 * 3.141592653589793 / 7) / u0, 10),
         "(8/μ =", number(8 / 0.3, 10), ")")

# %% [markdown]
# (2.7)–(2.8): dβ = dτ/((16μu + 15πv)(8μu + 3πv)) gives a homogeneous quadratic right-hand side.
# Its ray solutions u = A/β, v = B/β, and the approach to the origin.

# %%
h = similarity.homogeneous_system()
show("(2.7):", h["du/dbeta"], ",", h["dv/dbeta"])
show("(2.8) integrand:", h["dtau/dbeta"])
for A, B in similarity.ray_solutions():
    show("ray: A =", A, ", B =", B)
table(("as the motion ends", "value"), [(name.replace("_", " "), val) for name, val in similarity.end_of_slip().items()])

# %% [markdown]
# The same reduction under the exact law (1.3)/(1.5): the rates depend on k = v/(μu) only.

# %%
show("general rates:", similarity.general_rates())
g = similarity.general_orbit_integrands()
show("α(k) =", g["alpha"], ",  β(k) =", g["beta"])

verdicts("q = v/u*", "canonical coordinates*", "integral curves*", "(2.7)*", "tau*")
figure("fig4_phase_portrait")
figure("ode_solvers")
