# %% [markdown]
# # 2. The inner integrals Q_n(θ, k) (eq. 1.2)
#
# On the ray θ from I the contact is the chord q ∈ [q−, q+]; completing the square,
# −q² + 2qk cos θ + 1 − k² = a² − (q − k cos θ)² with a² = 1 − k² sin²θ, and with
# q = t + k cos θ every Q_n is an integral of sqrt(a² − t²) times a polynomial over [−a, a].
# SymPy finds the antiderivative; the package differentiates it back before using it.

# %%
import sympy as sp

from contensou_sym import contact
from contensou_sym.calculus import antiderivative
from contensou_sym.display import show, verdicts
from contensou_sym.symbols import a, k, t, theta

show("chord ends: (q₋, q₊) =", contact.chord_ends())
for n in (1, 2):
    integrand = sp.sqrt(a**2 - t**2) * (t + k * sp.cos(theta)) ** n
    G = antiderivative(integrand, t)
    show("∫", integrand, "dt =", G, "(checked by differentiation)")
    show(f"Q_{n}(θ, k) =", contact.Q(n))
verdicts("(1.2)", "(1.2')")

# %% [markdown]
# The θ-integrands of the three quantities.  The force density has a factor cos θ that the printed
# (1.2) omits; the moment about the contact centre has the remarkably simple density
# (3/16)(1 − k² sin²θ)², since Q_2 − k cos θ Q_1 = (π/8) a⁴.

# %%
show("F:", sp.factor(contact.force_density()))
show("M_h:", sp.factor(contact.moment_about_ic_density()))
show("M:", sp.factor(contact.moment_density()))
