# %% [markdown]
# # 3. The closed forms F(k), M(k), M_h(k) (eqs. 1.3, 1.5)
#
# For k ≤ 1 the instantaneous centre lies in the contact and θ runs over [0, π] (each chord through
# I once); for k > 1 the contact is seen from I under the angle 2θ*, sin θ* = 1/k.  Each
# θ-integral is elementary.

# %%
import sympy as sp

from contensou_sym import contact, paper
from contensou_sym.symbols import k

for name, label in (("force", "F/(Nf)"), ("moment", "M/(Nf\\varepsilon)"),
                    ("moment_about_ic", "M_h/(Nf\\varepsilon)")):
    inner, outer = contact.branches(name)
    print(f"{label} = {sp.latex(sp.factor(inner))}  (k \\le 1)")
    print(f"{' ' * len(label)}   {sp.latex(outer)}  (k > 1)")

# %% [markdown]
# Compared with the paper: (1.3) is confirmed; (1.5) is the moment about the contact centre,
# M = M_h − hF.

# %%
for e in paper.errata("section1"):
    if e.equation.startswith(("(1.3)", "(1.5)", "M_")):
        print(f"{e.equation:24s} {e.status:13s} {e.detail}")
print("F(1) =", sp.latex(contact.branches('force')[0].subs(k, 1)),
      "  M(1) =", sp.latex(contact.branches('moment')[0].subs(k, 1)))

# %% [markdown]
# ## Behaviour at k = 1 and the series at 0 and ∞ (analysis.py)
#
# Writing k = 1 + e², the difference between the k > 1 branch and the analytic continuation of
# the k ≤ 1 polynomial is a series in odd powers of e = sqrt(k − 1): its leading term fixes the
# smoothness class.  The paper claims F and F′ continuous and M continuous; in fact F and M are C²
# and M_h is C³, and no derivative jumps by a finite amount: the first discontinuous one blows up.

# %%
from contensou_sym import analysis

for name in contact.QUANTITIES:
    print(f"{name}: C^{analysis.smoothness_class(name)},  outer - inner ~",
          sp.latex(analysis.leading_singular_term(name)),
          "; jumps of derivatives 0..5:", [sp.latex(analysis.jump(name, n)) for n in range(6)])
    print("   k -> 0:  ", sp.latex(analysis.series_at_zero(name, 6)))
    print("   k -> oo: ", sp.latex(analysis.series_at_infinity(name, 6)))
for c in analysis.paper_claims():
    print(f"{c.equation} {c.subject}: {c.status}. {c.detail}")
