# %% [markdown]
# # 4. From the closed forms to few-ulp float64 code
#
# The closed forms of part 3 are exact, but evaluated as printed in float64 they fail: for k > 1
# the two terms $A(k)*asin(1/k)$ and $B(k)*sqrt(k**2 - 1)$ are each of size k² (F), k³ (M, $M_h$) while
# the result is of size 1, 1/k, k, so F loses about $2*log(k, 10)$ digits and M about $4*log(k, 10)$; asin(1/k) is
# ill-conditioned just above k = 1; and k² overflows in float64 for k > 10¹⁵⁴.  `contensou_sym.codegen`
# rewrites each quantity into pieces that are stable on their own range and **checks each
# rewrite symbolically against the derived expression**; the pieces are printed with SymPy's
# code printers into `numeric/_generated.py`.  This step shows each rewrite, the proof that it is
# exact, and the generated float64 kernels.

# %%
import sympy as sp

from contensou_sym import contact, emit, stable_forms
from contensou_sym.display import code, number, show, table, verdicts
from contensou_sym.symbols import z_inf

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
# In the code the rounding of v and of the constant is compensated with error-free
# transformations (Dekker's product, Knuth's sum): $v = v_h + v_l$ exactly, and
# $E(v) = E(v_h) + E_1(v_h)*v_l$ (E₁ = E′) up to a term of order $v_l**2$ (below 2⁻¹⁰⁰ relative); c·P is
# $c_hi*P + (err(c_hi*P) + c_lo*P)$.  That takes M from 2.8 to 2.2 ulp at worst on k ≤ 1, for a
# few vectorized flops.

# %%
for nm in NAMES:
    show(LETTER[nm], ": first-order compensation exact to $O(v_l**2)$, split constant to 2⁻¹⁰⁰:",
         HOLDS[bool(stable_forms.compensated_rewrite_holds(nm))])

# %% [markdown]
# ## $1 < k <= Min(k_c, sqrt(2))$: the closed form where nothing cancels
#
# Write the k > 1 branch as $A(k)*theta_star + B(k)*S$ with $S = sqrt((k - 1)*(k + 1))$ and
# $theta_star = 2*atan(1/(k + S))$ (= asin(1/k): same derivative, same value at k = 2; the half-angle
# form is well conditioned at k → 1 where asin(1/k) is not, and libm's atan is 2-3× faster than
# atan2).  $k_c$ is the first root > 1 of $A$ or $B$: on $1 < k <= k_c$ both terms are ≥ 0, so the sum loses
# nothing.  The piece ends at $Min(k_c, sqrt(2))$ ($sqrt(2)$ is $M$'s $k_c$), where the series takes over.
#
# Even without cancellation, the half-dozen roundings of this piece add up to a few ulp, so the piece is evaluated in double-double arithmetic (error-free transformations,
# which give the same exact values with or without FMA, hence the same numbers in the compiled
# and the NumPy paths); the only roundings left are libm's atan and the final one (≤ 1.1 ulp
# measured).  The piece is rare (1 < k ≤ √2), so its cost hardly shows.

# %%
show("$2*atan(1/(k + sqrt((k - 1)*(k + 1)))) = asin(1/k)$ for $k > 1$:", HOLDS[bool(stable_forms.theta_star_rewrite_holds())])
for nm in NAMES:
    nf = stable_forms.near_form(nm)
    show(LETTER[nm], ": $A$ =", sp.factor(nf.A.expr()), ", $B$ =", sp.factor(nf.B.expr()), ", $k_c$ =", nf.k_c)

# %% [markdown]
# ## k > √2: the series in z = 1/k², truncated by a proved bound
#
# With k = 1/s the branch is a sum of Laurent monomials times asin(s) and $sqrt(1 - s**2)$; the
# general terms of those two series (`sympy.fps`) give the general term $c_n$ of
# $Q = k**p*Sum(c_n*z**n, (n, 0, oo))$, checked against `sympy.series` of the closed form.  $c_n/(RisingFactorial(1/2, n)/factorial(n))$ is
# rational in n, so the ratio cₙ₊₁/cₙ is a rational function; |ratio| ≤ 1 for $n >= n_mono$ is
# proved by shifting $n = n_mono + m$ and checking that numerator and denominator polynomials in m
# have one-signed coefficients.  Then the tail after N terms is at most $Abs(c_N)*z**N/(1 - z)$, and
# N on each segment of k is the least order with tail ≤ 2⁻⁵⁶ × (a lower bound of the sum).
# The Taylor polynomial (cut at tail ≤ 2⁻⁶⁰) is then economized (Lanczos): rewritten exactly
# in the Chebyshev polynomials of the segment's z-interval, whose highest terms are dropped
# while tail + Σ|dropped coefficients| ≤ 2⁻⁵⁶ of the sum — about half the terms of the Taylor
# polynomial for the same proved error.

# %%
rows = []
for nm in NAMES:
    ser = stable_forms.large_k_series(nm)
    head = sum(ser.coeff(i) * z_inf**i for i in range(4))
    show(LETTER[nm], f": $k**{ser.p}$·(", head, "+ …), $z = 1/k**2$; cₙ₊₁/cₙ =", ser.ratio,
         f", $n_mono = {ser.n_mono}$")
    show("the series equals the closed form to $O(z**12)$:", HOLDS[bool(stable_forms.series_rewrite_holds(nm, N=12))])
    segs = stable_forms.series_segments(nm)
    for i, (k_lo, N) in enumerate(segs):
        k_hi = segs[i + 1][0] if i + 1 < len(segs) else sp.oo
        coeffs, err, NT = stable_forms.economized(nm, k_lo, k_hi)
        rows.append((nm, sp.Interval.Lopen(k_lo, k_hi), N, NT, len(coeffs) + 1, number(float(err), 3)))
table(("quantity", "segment of k", "series terms", "Taylor terms", "economized terms", "proved error ≤"), rows)

# %% [markdown]
# ## The generated code
#
# The series from k = 2 on is used with the order its start needs (20 terms for F, 21 for M)
# for every larger k: extra terms are cheaper than branches; (√2, 2] has its own economized
# series (a Horner sum instead of a double-double chain with a square root, a division and an atan).  The loop kernels evaluate the k ≤ 1
# piece and that series for every k in a branch-free loop that the compiler vectorizes and
# select one; a second loop lists the few k in (1, 2] without a branch, and a third evaluates
# them four at a time, statement by statement interleaved and branch-free (the double-double
# chains are long and latency-bound, so independent lanes run in parallel), with the exact
# product error of the double-double arithmetic from one fused multiply-add (the NumPy twin
# gets the same exact value from Dekker's splitting).  Fit (1.4) is p/q with deg p = deg q, so above 2¹⁰⁰⁰ (where
# |fit − 1| ≤ (8/3π)/k is far below an ulp) its limit 1 is returned instead of ∞/∞.  The scalar code (lambdify's
# `math` printer) is compiled by numba; the NumPy printer gives the fallback from the same
# expression trees (and the libm atan), so both paths give the same numbers.  The NumPy twin
# gathers each piece's k by index and evaluates it in cache-sized blocks; the double-double code
# drops the low parts that are exact zeros (k, dyadic constants) and writes products by powers
# of two as two multiplications, which changes no number (docs/numeric_speed.md).

# %%
code("\n".join(emit.build_friction_module().splitlines()[20:60]))
verdicts("codegen", "stable rewrites*", "generated F, M*")
