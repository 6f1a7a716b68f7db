# %% [markdown]
# # 11. Proved, not sampled: the error bounds enclosed by ball arithmetic
#
# Every maximum error the package states — of the fits (1.4), (1.6), of each rung of the rational
# ladder, of each split law — was first found by sampling the error on a dense grid and refining
# the extrema the grid saw.  That finds the peaks the grid saw and proves nothing about the ones it
# missed.  Here each maximum is *proved*: in ball arithmetic (Arb, through python-flint) every
# number is an interval that provably holds the exact value, rounding included, and the maximum
# of $abs(e)$ over $0 <= k <= oo$ is enclosed in $[lo, hi]$ with $hi - lo$ ≤ 1e-10 $hi$.
# This step shows the exact law as the proofs evaluate it, how a maximum is enclosed, and the
# enclosures of the two fits, of every law of the ladders and of the uniform-pressure fits; the
# checks at the foot say whether each enclosure holds the maximum the package states.
#
# **The exact law in balls.**  The proofs evaluate the derived closed forms of (1.3), (1.5) — the
# same SymPy expressions, printed into Arb operations, not a transcription — on three pieces, each
# in a variable in which the law is analytic on the closed piece:
# $0 <= k <= 1$ in $k$ (the polynomial branch); $1 <= k <= 13/5$ in $y = sqrt(1 - 1/k**2)$, where
# $asin(1/k) = acos(y)$ and $sqrt(k**2 - 1) = y*k$ absorb the square-root branch point of $k = 1$ (no
# evaluation across it); $13/5 <= k <= oo$ in $u = 1/k$, where $F$ and $k*M$ are power series in $u$ with exact
# rational coefficients (the cancellation of the closed form at large $k$ happens exactly, in ℚ) and
# a rigorous bound on the tail.

# %%
import mpmath as mp
import sympy as sp

from contensou_sym.display import number, show, table, verdicts
from contensou_sym.generate import _ladder_data, _split_ladder_data
from contensou_sym.proofs import fit_max_error
from contensou_sym.proofs.exact_law import U, hertz_law



def _ratio(x):
    """An end of an enclosure (a Fraction) as an mpf."""
    with mp.workdps(30):
        return mp.mpf(x.numerator) / x.denominator


for name in ("force", "moment"):
    X = hertz_law(name)
    head = sum(sp.Rational(c.numerator, c.denominator) * U**j for j, c in enumerate(X.far_coeffs[:9]))
    show("$F$ =" if name == "force" else "$k*M$ =", head, "+ …, every coefficient of the tail at most",
         sp.Rational(X.far_bound.numerator, X.far_bound.denominator), "in absolute value")

# %% [markdown]
# ## The enclosure
# On a subinterval $[a, b]$ of a piece, with midpoint $m$ and half-width $r$, Taylor's theorem bounds
#
# $$ abs(e(s)) <= Sum(abs(e_j(m))*r**j, (j, 0, 11)) + abs(c_12)*r**12 $$
#
# — the coefficients $e_j(m)$ of $e$ at the point $m$ (balls of tiny radius: the derivatives are
# computed at a point, where the cancellation of $e = R/X - 1$ costs nothing) and $c_12$ of $e$ over
# the whole ball $[a, b]$ (it holds $Derivative(e(eta), (eta, 12))$/12! for every $eta$ there).  The lower bound is
# $abs(e(m))$ itself.  Best-first search splits the subinterval of largest bound until that bound is
# within 1e-10 of the best lower bound; the subintervals left hold every point where $abs(e)$
# reaches $lo$, which is where the maximum lies.

# %%
rows = []
for name, eq in (("force", "(1.4)"), ("moment", "(1.6)")):
    for kind in ("rel", "abs"):
        enc = fit_max_error(name, kind)
        (k_lo, k_hi), = enc.k_intervals
        rows.append((eq, {"rel": "relative", "abs": "absolute"}[kind], number(_ratio(enc.lo), 13),
                     number(_ratio(enc.hi), 13), number(float(enc.width), 2),
                     sp.Interval(sp.Float(float(k_lo), 7), sp.Float(float(k_hi), 7)), enc.evaluations))
table(("fit", "error", "lo", "hi", "relative width", "$k$ of the maximum", "ball evaluations"), rows)
verdicts("*proved*")

# %% [markdown]
# ## The ladders, proved
# The same enclosure for every committed law; its $hi$, rounded up, is the law's `max_error` in
# `numeric.law(tol)`.  A minimax law levels its error: several extrema are equal to about 1e-14, and
# the $k$-intervals of all of them are kept (the maximum may lie in any).

# %%
rows = []
for table_name, data, measured in (("ladder", _ladder_data.PROVED, _ladder_data.CERTIFIED),
                                   ("split", _split_ladder_data.PROVED,
                                    {key: cert for key, (_, cert) in _split_ladder_data.SPLIT.items()})):
    for key, (lo, hi, ks) in data.items():
        rows.append((key.replace(":", " "), number(abs(mp.mpf(measured[key][0])), 10), number(mp.mpf(lo), 10),
                     number(mp.mpf(hi), 10), len(ks)))
table(("law", "measured max", "proved lo", "proved hi", "$k$-intervals"), rows)

# %% [markdown]
# ## The uniform pressure
# The same for the flat punch, whose law has complete elliptic integrals $K$, $E$: exact series near
# $k = 0$ and $k -> oo$, Arb's $K$ with $E$ by Legendre's relation in between, and at $k = 1$ — where $K$
# has a logarithmic singularity and the law's higher derivatives are infinite — an enclosure from the
# expansion of $K$ about $m = 1$ (DLMF 19.12.1).  The fits of odd split have their maximum exactly at $k = 1$.

# %%
from contensou_sym.derive import uniform
from contensou_sym.proofs import uniform as proofs_uniform

rows = []
for (name, n), fits in uniform.pade_fits(3).items():
    for a, law, err, at in fits:
        enc = proofs_uniform.fit_max_error(name, n, a)
        rows.append(({"force": "$F$", "moment": "$M$"}.get(name, name), n, a, number(err, 12),
                     number(_ratio(enc.lo), 13), number(_ratio(enc.hi), 13), enc.evaluations))
table(("quantity", "$n$", "$a$", "sampled max", "proved lo", "proved hi", "ball evaluations"), rows)
verdicts("uniform*proved*")

# %% [markdown]
# ## The cost
# A proof costs a few hundred ball evaluations for a law with one peak, a few thousand for a
# minimax or split law of high degree (every levelled extremum must be resolved to 1e-10): from
# 0.2 s to a few seconds each, under three minutes of processor time for all 80 when first proved;
# `contensou-sym verify` keeps the results in the derivation store, so a second run and the tests
# read them.  docs/proofs.md has the figures.
