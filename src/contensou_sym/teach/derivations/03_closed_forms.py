# %% [markdown]
# # 3. The closed forms F(k), M(k), $M_h(k)$ (eqs. 1.3, 1.5)
#
# For k ≤ 1 the instantaneous centre lies in the contact and θ runs over [0, π] (each chord through
# I once); for k > 1 the contact is seen from I under the angle 2θ*, $sin(theta_star) = 1/k$.  Each
# θ-integral is elementary.  This step gives F, M and $M_h$ in closed form on both sides of k = 1,
# compares them with the printed (1.3), (1.5), and finds how smooth they are at k = 1 and how they
# behave at 0 and ∞.

# %%
import sympy as sp

from contensou_sym import contact
from contensou_sym.display import show, verdicts
from contensou_sym.symbols import k

for name, label in (("force", "$F/(N*f)$"), ("moment", "$M/(N*f*eps)$"), ("moment_about_ic", "$M_h/(N*f*eps)$")):
    inner, outer = contact.branches(name)
    show(f"{label} =", sp.Piecewise((sp.factor(inner), k <= 1), (outer, True)))

# %% [markdown]
# Compared with the paper: (1.3) is confirmed; (1.5) is the moment about the contact centre,
# $M = M_h - h*F$.

# %%
verdicts("(1.3) *", "(1.5) *", "M_h integrals*", "M_f*", "moment about C*", "transverse force*")
show("F(1) =", contact.branches("force")[0].subs(k, 1), ",  M(1) =", contact.branches("moment")[0].subs(k, 1))

# %% [markdown]
# ## Behaviour at k = 1 and the series at 0 and ∞ (analysis.py)
#
# Writing $k = 1 + e**2$, the difference between the k > 1 branch and the analytic continuation of
# the k ≤ 1 polynomial is a series in odd powers of $e = sqrt(k - 1)$: its leading term fixes the
# smoothness class.  The paper claims F and F′ continuous and M continuous; in fact F and M are C²
# and $M_h$ is C³, and no derivative jumps by a finite amount: the first discontinuous one blows up.

# %%
from contensou_sym import analysis

LETTER = {"force": "F", "moment": "M", "moment_about_ic": "$M_h$"}
SUP = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
for name in contact.QUANTITIES:
    show(f"{LETTER[name]}: C{str(analysis.smoothness_class(name)).translate(SUP)} at k = 1; outer − inner ∼",
         analysis.leading_singular_term(name), "; jumps of the derivatives of order 0…5:",
         [analysis.jump(name, n) for n in range(6)])
    show("k → 0:", analysis.series_at_zero(name, 6))
    show("k → ∞:", analysis.series_at_infinity(name, 6))
verdicts("F continuous*", "F' continuous*", "M continuous*", "F = *", "M(0)*", "M ~*", "smoothness class*",
         "series of*")

# %% [markdown]
# ## The independent reference
#
# `contensou_sym.reference` integrates the Coulomb elements over the contact by 2-D quadrature in
# mpmath, with no closed form: it agrees with the closed forms to the digits below.

# %%
verdicts("reference*")
