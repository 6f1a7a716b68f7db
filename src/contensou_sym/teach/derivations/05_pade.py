# %% [markdown]
# # 5. The fractional-linear fits (1.4), (1.6), how good they are, and a ladder of better laws
#
# The paper replaces the exact law (1.3), (1.5) by fractional-linear ("Padé") fits chosen by their
# behaviour at the two ends of the range of k = v/(ε|ω|): (1.4) keeps the slope F'(0) and the
# limit F(∞) = 1, (1.6) keeps M(0) and the decay M ~ 1/(5k).  We derive both from these
# conditions, list what they keep and what they lose, measure their error over all k, and build
# rational laws of higher degree that keep the physics and are much more accurate.

# %%
import mpmath as mp
import sympy as sp

from contensou_sym import pade
from contensou_sym.generate import _ladder_data
from contensou_sym.display import figure, number, show, table, verdicts
from contensou_sym.generate import ladder_laws

c = pade.pade_conditions()
show("conditions read off the derived law:",
     *[p for j, (n, v) in enumerate(c.items()) for p in (("; " if j else "") + n.replace("oo", "∞") + " =", v)])
show("(1.4): F ≈", pade.force_pade())
show("(1.6): M ≈", pade.moment_pade())
verdicts("(1.4)*", "(1.6)*")

# %% [markdown]
# ## What the fits keep
# Series of the exact law: F = (3π/8)k − (3π/32)k³ on k ≤ 1 and F = 1 − 1/(10k²) − … at ∞;
# M = 3π/16 − (3π/16)k² + … and M = 1/(5k) + 1/(70k³) + … .  Neither fit has the right next term
# at ∞ (both acquire a spurious term one power of 1/k too early), and (1.6) has a slope at 0 where
# the exact M has none.

# %%
table(("quantity", "property", "exact law", "fit", "kept?"),
      [(name, prop, exact, approx, "kept" if ok else "LOST")
       for name, fit in (("force", pade.force_pade()), ("moment", pade.moment_pade()))
       for prop, (exact, approx, ok) in pade.preserved_properties(fit, name).items()])

# %% [markdown]
# ## How well: maximum errors over k ∈ [0, ∞)
# The error e(k) is sampled on a dense grid in t = k/(1 + k) and every sign change of e'(k) is
# refined by a bracketing root finder (mpmath ``findroot``); the limits at k = 0 and ∞ are exact.

# %%
for (name, kind), rep in pade.paper_fit_errors().items():
    show(f"{'(1.4)' if name == 'force' else '(1.6)'} {kind} error: max |e| =", number(abs(rep.value), 6),
         "(e =", number(rep.value, 6), ") at k =", number(rep.k, 6))
verdicts("max errors of (1.4)*")
figure("fig2_friction_law")

# %% [markdown]
# ## The ladder
# *Two-point Padé* laws of degree n match a terms of the series at 0 and 2n − a at ∞ (of the
# splits that keep the physics, the most accurate); *minimax* laws are best in relative error on
# [0, ∞) (Remez in t = k/(1 + k)), with as few extra end conditions as the physics needs.  Each
# keeps F(0) = 0, F → 1, M(0) = 3π/16, M ~ 1/(5k) exactly and is proved free of poles on [0, ∞),
# with F ≤ 1, F increasing, M decreasing (Descartes' rule on Möbius images, exact over ℚ[π]).

# %%
rows = []
for name in pade.QUANTITY_NAMES:
    for law in ladder_laws.ladder(name):
        val, kmax = _ladder_data.CERTIFIED[f"{name}:{law.family}:{law.n}"]
        cond = f"a = {law.split[0]}, b = {law.split[1]}" if law.family == "pade" else f"c₀ = {law.split[0]}, c₁ = {law.split[1]}"
        rows.append((law.name, name, cond, number(abs(mp.mpf(val)), 4), number(mp.mpf(kmax), 4)))
table(("law", "quantity", "conditions", "max rel. error", "at k"), rows)
verdicts("ladder*")
figure("ladder_errors")
figure("law_cost_error")

# %% [markdown]
# Two laws written out: the two-point Padé [2/2] for F and the minimax [2/3] for M.

# %%
show("F ≈", sp.nsimplify(ladder_laws.pade_rung("force", 2).expr()))
show("M ≈", sp.N(ladder_laws.minimax_law("moment", 3).expr(), 8))
