# %% [markdown]
# # 1. The Hertz contact and Coulomb's law for each element (section 1, eq. 1.1)
#
# Contact occurs over a circle of radius ε with the Hertz pressure
# $sigma(rho) = 3*N/(2*pi*eps**2)*sqrt(1 - rho**2/eps**2)$.  The slip of the contact is a rotation with angular
# velocity ω about the instantaneous centre of velocities I, at distance h = v/ω from the centre C.
# Each element of the contact carries a Coulomb force of magnitude f σ dA opposite to its own
# slip velocity.  We put I at the origin and C at (h, 0).  This step derives the integrand of
# (1.1) and the radicand of (1.2) from these three inputs, and checks them against the print.

# %%
import sympy as sp

from contensou_sym import contact
from contensou_sym.display import show, verdicts
from contensou_sym.symbols import h, x, y

show("Hertz pressure: σ(ρ) =", contact.hertz_pressure())
show("load carried: ∬ σ dA =", contact.normal_load())

# %% [markdown]
# The slip velocity of a point P = (x, y) is ω ẑ × P; the centre C = (h, 0) moves with speed ωh,
# so v = ωh and $k = h/eps = v/(eps*omega)$.

# %%
w = contact.slip_velocity()
show("slip velocity: w(x, y) =", w)
show("slip of C: w(h, 0) =", w.subs({x: h, y: 0}))
show("Coulomb element: dF/dA =", sp.simplify(contact.elementary_force()))

# %% [markdown]
# In polar coordinates (r, θ) about I, with q = r/ε, the projection of the element on the slip of
# C is f σ cos θ — the integrand of (1.1) — and the square root of the Hertz pressure becomes the
# radicand of (1.2).

# %%
show("(1.1) integrand:", contact.force_per_area())
show("(1.2) radicand:", contact.radicand())
verdicts("sigma*", "(1.1)", "(1.2) radicand")
