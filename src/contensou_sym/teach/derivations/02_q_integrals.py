# %% [markdown]
# # 2. The inner integrals $Q_n(theta, k)$ (eq. 1.2)
#
# On the ray θ from I the contact is the chord q ∈ [q₋, q₊]; completing the square,
# $-q**2 + 2*q*k*cos(theta) + 1 - k**2 = a**2 - (q - k*cos(theta))**2$ with $a**2 = 1 - k**2*sin(theta)**2$, and with
# $q = t + k*cos(theta)$ every $Q_n$ is an integral of $sqrt(a**2 - t**2)$ times a polynomial over [−a, a].
# SymPy finds the antiderivative; the package differentiates it back before using it.  This step
# gives $Q_1$, $Q_2$ in closed form and the θ-integrands of F, $M_h$ and M, and finds the factor
# cos θ that the printed (1.2) omits.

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
    show(f"$Q_{n}(theta, k)$ =", contact.Q(n))
verdicts("(1.2)", "(1.2')")

# %% [markdown]
# The θ-integrands of the three quantities.  The force density has a factor cos θ that the printed
# (1.2) omits; the moment about the contact centre has the remarkably simple density
# $(3/16)*(1 - k**2*sin(theta)**2)**2$, since $Q_2 - k*cos(theta)*Q_1 = (pi/8)*a**4$.

# %%
show("F:", sp.factor(contact.force_density()))
show("$M_h$:", sp.factor(contact.moment_about_ic_density()))
show("M:", sp.factor(contact.moment_density()))
