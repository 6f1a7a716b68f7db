# %% [markdown]
# # 4. From the closed forms to few-ulp float64 code
#
# The closed forms of part 3 are exact, but evaluated as printed in float64 they fail: for k > 1
# the two terms $A(k)*asin(1/k)$ and $B(k)*sqrt(k**2 - 1)$ are each of size k² (F), k³ (M, $M_h$) while
# the result is of size 1, 1/k, k, so F loses about $2*log(k, 10)$ digits and M about $4*log(k, 10)$; asin(1/k) is
# ill-conditioned just above k = 1; and k² overflows in float64 for k > 10¹⁵⁴.  The kernels are built the
# way a libm builds asin: a polynomial per piece, its error located once, the rounding of its
# float64 program bounded a priori, and nothing but + − × ÷ and one square root at run time
# (`contensou_sym.generate.friction_kernels`, printed into `numeric/_friction_generated.py`).
# This step shows each piece, the proof that its form is the derived branch, its error budget,
# and the generated kernels.

# %%
import sympy as sp

from contensou_sym import contact, stable_forms
from contensou_sym.derive import hertz_fits
from contensou_sym.display import code, number, show, table, verdicts
from contensou_sym.generate import friction_kernels

NAMES = ("force", "moment", "moment_about_ic")
LETTER = {"force": "$F$", "moment": "$M$", "moment_about_ic": "$M_h$"}
HOLDS = {True: "holds", False: "does NOT hold"}
v = sp.Symbol("v")

# %% [markdown]
# ## k ≤ 1: the polynomial branch in the best variable
#
# Each branch is $c*k**j*E(k**2)$.  E is written in Horner form in $v = k**2$ or $v = 1 - k**2 =
# (1 - k)*(1 + k)$ (computed without cancellation), whichever has the smaller Horner condition
# number $Sum(Abs(e_i)*Abs(v)**i, (i, 0, n))/Abs(E)$ on [0, 1].  For M the variable 1 − k² turns 3k⁴ − 8k² + 8 (condition
# 6 at k = 1) into 3 + 2v + 3v² (all terms positive, condition 1).

# %%
for nm in NAMES:
    f = stable_forms.inner_form(nm)
    E = sum(c * v**i for i, c in enumerate(f.coeffs))
    vname = {"k2": "k²", "w_in": "1 − k²"}[f.var]
    show(LETTER[nm], f": $c*k**{f.j}*E(v)$ with $c$ =", f.const, ", $E(v)$ =", E, f", $v$ = {vname}, condition",
         number(f.cond, 3))
    assert sp.simplify(f.expr() - contact.branches(nm)[0]) == 0

# %% [markdown]
# Where it halves the a-priori bound (the moments, c·E(v) with E of degree 2), the value is
# $K_0 + K_1*v + K_2*v**2$ ($K_i = c*e_i$) with the head computed exactly by error-free
# transformations (Dekker's product, Knuth's and Dekker's sums): $v = v_h + v_l$ exactly,
# $K_1*v_h = a_h + a_l$, $K_0 + a_h = s + e$; only the small tail
# $K_1*v_l + 2*K_2*v_h*v_l + K_2*v_h**2$ and the last two additions round.  The tail is exact to
# $O(v_l**2)$ (below 2⁻¹⁰⁰ relative), the split constants $K_0$, $K_1$ to 2⁻¹⁰⁰.  The exact product
# error is one fused multiply-add in the compiled code and Dekker's splitting in the NumPy twin:
# the same number.

# %%
for nm in NAMES:
    if stable_forms.has_compensated_form(nm):
        show(LETTER[nm], ": head exact, tail exact to $O(v_l**2)$, split constants to 2⁻¹⁰⁰:",
             HOLDS[bool(stable_forms.compensated_rewrite_holds(nm))])

# %% [markdown]
# ## k > 1: one polynomial in t = 3S/(2k + S)
#
# With $y = S/k = sqrt(1 - 1/k**2)$ the branch is analytic on the closed interval y ∈ [0, 1]
# (part 5's split ladder: a power series in y at k = 1 and in 1 − y² at k = ∞); its nearest
# singularities are y = −1 and y = ∞.  The Möbius map $t = 3*y/(2 + y)$ keeps [0, 1] and sends
# them to t = −3 and t = 3, which roughly doubles the convergence rate of polynomials (degree 17
# instead of 22 for F to below 2⁻⁵⁵).  The kernels evaluate $F = P_F(t)$, $M = P_M(t)/(2*k + S)$,
# $M_h = P_G(t)*k$, so the fitted targets are F, M·(2k + S) and $M_h/k$, each with an exact end
# value at t = 1 (k = ∞) that the fit keeps.  In code, $1 - t = 2/((k + S)*(2*k + S))$ (since
# k² − S² = 1) keeps its relative accuracy as k → ∞, where t itself would not.

# %%
show("$t = 3*y/(2 + y)$ with $y = S/k$, and $y = 2*t/(3 - t)$:", HOLDS[bool(hertz_fits.moebius_holds())])
for nm in NAMES:
    show(LETTER[nm], ": target", hertz_fits.target(nm), ", value at t = 1:", hertz_fits.end_value(nm))

# %% [markdown]
# ## The error budget of every piece
#
# The model error is the largest $Abs(P/H - 1)$ over t ∈ [0, 1] with the float64 coefficients
# taken as exact numbers, located at 50 digits (every sign change of the derivative on a dense
# grid, refined), and required below a quarter ulp.  The evaluation bound is a-priori: the
# float64 program is followed operation by operation in interval arithmetic over a cover of all
# floats k of the piece, with the standard model of rounding (`contensou_sym.generate.rounding`);
# the error of the computed 1 − t enters through the derivative of the rest of the program.

# %%
FORMS = (("min(P, 1)", "$Min(P, 1)$"), ("P/(2k + S)", "$P/(2*k + S)$"), ("P k", "$P*k$"),
         ("1 - k^2", "$1 - k**2$"), ("k^2", "$k**2$"), ("t - 1/2", "$t - 1/2$"))


def form_text(form: str) -> str:
    for plain, formula in FORMS:
        form = form.replace(plain, formula)
    return form


def domain(text: str) -> sp.Interval:
    return sp.Interval(0, 1) if text == "[0, 1]" else sp.Interval.Lopen(1, sp.oo)


rows = []
for nm in NAMES:
    for piece in friction_kernels.pieces(nm):
        rows.append((LETTER[nm], domain(piece.domain), form_text(piece.form), number(piece.model, 3),
                     number(piece.bound, 3)))
table(("quantity", "k", "form", "model error (ulp)", "a-priori bound (ulp)"), rows)

# %% [markdown]
# ## The generated code
#
# Each piece is a straight-line program (`contensou_sym.generate.straight_line`), printed once as
# the body of a numba loop (both pieces for every k and a select, so the loop vectorises), once
# as NumPy code (each piece on its own k, the selections it does not need removed), and once as
# C: every operation the same IEEE-754 operation, no fused multiply-add, so the three give the same
# numbers bit for bit.

# %%
code("\n".join(friction_kernels.numeric_source().splitlines()[:60]))
verdicts("codegen", "stable rewrites*", "generated F, M*")
