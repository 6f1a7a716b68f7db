# %% [markdown]
# # 1. The Hertz contact and Coulomb's law for each element (section 1, eq. 1.1)
#
# Contact occurs over a circle of radius ε with the Hertz pressure
# σ(ρ) = 3N/(2πε²) sqrt(1 − ρ²/ε²).  The slip of the contact is a rotation with angular
# velocity ω about the instantaneous centre of velocities I, at distance h = v/ω from the centre C.
# Each element of the contact carries a Coulomb force of magnitude f σ dA opposite to its own
# slip velocity.  We put I at the origin and C at (h, 0).

# %%
import sympy as sp

from contensou_sym import contact, paper
from contensou_sym.symbols import N, eps, h, omega, x, y

sigma = contact.hertz_pressure()
print("Hertz pressure:  \\sigma(\\rho) =", sp.latex(sigma))
print("load carried:    \\iint \\sigma\\,dA =", sp.latex(contact.normal_load()))

# %% [markdown]
# The slip velocity of a point P = (x, y) is ω ẑ × P; the centre C = (h, 0) moves with speed ωh,
# so v = ωh and k = h/ε = v/(εω).

# %%
w = contact.slip_velocity()
print("slip velocity:   w(x, y) =", sp.latex(w.T))
print("slip of C:       w(h, 0) =", sp.latex(w.subs({x: h, y: 0}).T))
dF = contact.elementary_force()
print("Coulomb element: dF/dA =", sp.latex(sp.simplify(dF.T)))

# %% [markdown]
# In polar coordinates (r, θ) about I, with q = r/ε, the projection of the element on the slip of
# C is f σ cos θ — the integrand of (1.1) — and the square root of the Hertz pressure becomes the
# radicand of (1.2).

# %%
print("(1.1) integrand: ", sp.latex(contact.force_per_area()))
print("(1.2) radicand:  ", sp.latex(contact.radicand()))
for e in paper.errata("section1"):
    if e.equation in ("(1.1)", "(1.2) radicand", "sigma (section 1)"):
        print(f"paper {e.equation}: {e.status}")
