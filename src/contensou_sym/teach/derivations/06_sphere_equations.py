# %% [markdown]
# # 6. The rolling sphere: Newton–Euler → (2.1)–(2.6) (section 2)
#
# A homogeneous ball of radius $R$ and mass $m$ on the plane $z = 0$:
#
# $J*Derivative(omega, t)$ = $(-R*e_z)$ × $F$ + $M_z*e_z$,  $m*Derivative(r, t, 2) = F$,  $J = 2*m*R**2/5$,
#
# with the friction force F of (1.4), opposite to the slip of the contact point, and the pivoting
# moment of (1.6), opposite to the spin.  Every equation below is derived by
# `contensou_sym.sphere` and compared with the printed one by `contensou_sym.paper`:
# this step derives (2.1)–(2.6), the first integrals and the quadratures of section 2.

# %%

from contensou_sym import sphere
from contensou_sym.display import show, verdicts

show("J = ∫ (x² + y²) dm =", sphere.inertia())
show("(2.1) $(v_x, v_y)$ =", sphere.contact_velocity().T)
show("(2.3) $(F_x, F_y)$ =", sphere.friction_force().T)
show("(2.4) torque about the centre =", sphere.friction_torque().T)

# %% [markdown]
# Newton–Euler (2.5), solved for the accelerations; the right-hand sides depend on the velocities
# only, not on the position or orientation.

# %%
for key, rhs in sphere.newton_euler().items():
    show(f"$Derivative({key}, t)$ =", rhs)

# %% [markdown]
# The change to $(omega_x, omega_y, u, v, alpha)$ with $u = R*omega_z$, $mu = eps/R$ and $tau = (3*pi*N*f/(2*m))*t$ gives (2.6).
# The slip velocity obeys $Derivative(v_x, t) = Derivative(x, t, 2) - R*Derivative(omega_y, t) = (7/2)*F_x/m$
# (and likewise $v_y$), so it stays parallel to itself: $Derivative(alpha, tau) = 0$.

# %%
for key, rhs in sphere.reduced_system().items():
    show(f"$Derivative({key}, tau)$ =", rhs)

# %% [markdown]
# First integrals and quadratures ($alpha = 0$): $omega_x$ and $7*R*omega_y + 5*v$ are constant, so with the
# constant $C = 7*R*omega_y + 5*v$, $omega_y = (C - 5*v)/(7*R)$, $xdot = (C + 2*v)/7$, $ydot = -R*omega_x$.  Both printed
# quadratures for x and y are right (the slip is along x when α = 0).

# %%
for name, (integral, d) in sphere.first_integrals().items():
    show("d/dτ [", integral, "] =", d)
for name, expr in sphere.quadratures().items():
    show(f"${name}$ =", expr)
DOTS = {"xddot": "ẍ", "yddot": "ÿ", "omega_y dot": "ω̇_y"}
show("residuals against (2.5):", *[p for j, (name, r) in enumerate(sphere.quadrature_rates_check().items())
                                    for p in (("; " if j else "") + f"{DOTS.get(name, name)}:", r)])

# %% [markdown]
# The printed formulas of section 2, compared.

# %%
verdicts("(2.*", "first integrals", "quadrature*", "section 2 quadratures")
