"""Rational friction laws in float64 and :func:`law`: the cheapest law good to a tolerance.

The ladder (derived and certified in :mod:`contensou_sym.rational`, coefficients generated into
``_laws_generated.py``) holds, for F = F̂/(Nf) and M = M̂/(Nfε) as functions of k = v/(ε|ω|),

* the two-point Padé laws ``pade[m/n]`` (``pade[1/1]`` is (1.4) 3πk/(8 + 3πk), ``pade[0/1]`` is
  (1.6) 3π/(16 + 15πk)), and
* the minimax laws ``minimax[m/n]`` (best relative error on [0, ∞) under the end conditions),

each evaluated as F = t·P(t)/Q(t), M = (1 − t)·P(t)/Q(t) with t = k/(1 + k), so nothing
overflows for large k and k = inf gives the limits F = 1, M = 0.  Every law keeps F(0) = 0,
F → 1, M(0) = 3π/16, M ~ 1/(5k), has no pole on [0, ∞), F ≤ 1, F increasing, M decreasing.
Its ``max_error`` is a proved upper bound of the max relative error of the law with exact
coefficients (the upper end of a ball-arithmetic enclosure, :mod:`contensou_sym.proofs.ladders`;
``proved`` is True); its float64 kernel adds at most ``float64_error`` (a proved a-priori rounding bound, :func:`contensou_sym.rational.
kernel_rounding_bound`; 1e-15 to 1e-10, largest for the minimax laws of degree 7).

The split ladder (:mod:`contensou_sym.split_ladder`, generated into ``_split_laws_generated.py``)
continues it down to the float64 floor: ``split[y^d]`` is the exact law on k ≤ 1 (a polynomial
there) and on k > 1 a polynomial of degree d in y = sqrt(1 − 1/k²), F ≈ P(y), M ≈ P(y)/k, with
the value and the C² join at k = 1 and the limit at ∞ exact.  Its ``max_error`` is the proved
approximation error (over k > 1; it is 0 on k ≤ 1); the float64 evaluation adds a few ulp
(``SPLIT_FLOAT64_REL``, measured).

``law(tol)`` answers "model no more than the problem needs": the law whose max relative error on
[0, ∞) — proved approximation error plus float64 evaluation error — is ≤ tol at the least cost
per value, falling back on the exact law
(:func:`contensou_sym.numeric.force`, :func:`contensou_sym.numeric.moment`).  The cost is the
deterministic operation count of :mod:`contensou_sym.numeric.cost` (the same choice on every
machine; measured timings are in ``benchmarks/bench_laws.py`` only).

Every bound is relative, on every float k (subnormal, the top binade, inf), except where a value
is itself subnormal (F for k < 2^−1022/1.18, M for k > ~9e306): there no float is nearer than the
spacing 2^−1074 of the subnormals, and the values carry that much absolute error on top
(measured, ``tests/test_numeric_laws.py``: within bound·|F| + 2^−1074 on both paths).

NumPy only (numba, if installed, compiles the generated loops, which have the coefficients as
literals); SymPy and mpmath are never imported here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from . import _laws_generated as _gen
from . import _split_laws_generated as _split_gen
from ..base.args import choice, real
from ._kernels import evaluate
from .cost import kernel_cost, op_count

__all__ = ["RationalLaw", "SplitLaw", "Law", "ladder", "split_ladder", "law", "total_error", "exact_cost", "EXACT_MAX_REL",
           "SPLIT_FLOAT64_ULP", "SPLIT_FLOAT64_REL", "QUANTITIES"]

QUANTITIES = ("force", "moment", "both")

# The exact law's float64 relative error bound (a few ulp; tests/test_every_float.py measures
# ≤ 3 ulp against mpmath on every float).  No tolerance below it can be met.
EXACT_MAX_REL = 1e-15

# The split laws' float64 evaluation error, in ulps of the result, against the law itself in
# mpmath (tests/test_split_ladder.py measures every kernel at k = 1 ± 2^-j, on a log grid and far
# out).  law(tol) counts it on top of the certified approximation error, so a split law is chosen
# only when both together stay within tol.
SPLIT_FLOAT64_ULP = 8
SPLIT_FLOAT64_REL = SPLIT_FLOAT64_ULP * 2.0**-52


def _evaluate(module: Any, fname: str, k: Any, nout: int) -> list:
    """The generated kernel ``fname`` of ``module`` at k (:func:`._kernels.evaluate`)."""
    return evaluate(k, getattr(module, f"{fname}_array"), nout, getattr(module, f"{fname}_loop"))


@dataclass(frozen=True)
class RationalLaw:
    """One law of the ladder for one quantity; ``max_error`` bounds its max relative error on
    k ∈ [0, ∞] (the law with exact coefficients; ``proved``: the bound is the upper end of a
    ball-arithmetic enclosure), attained near ``k_at_max``; ``float64_error`` bounds what the
    rounding of its float64 kernel adds to that (relative to the exact law; proved a priori,
    ``float64_proved``); :attr:`cost` its weighted operation count."""

    key: str
    name: str
    quantity: str
    n: int
    num: tuple[float, ...]
    den: tuple[float, ...]
    max_error: float
    k_at_max: float
    float64_error: float
    proved: bool = False

    _module = _gen
    float64_proved = True

    @property
    def cost(self) -> int:
        """Weighted operation count per value (:func:`contensou_sym.numeric.cost.op_count`)."""
        return op_count(getattr(self._module, self.key.replace(":", "_") + "_array"))

    def __call__(self, k: Any) -> np.ndarray | np.float64:
        return _evaluate(self._module, self.key.replace(":", "_"), k, 1)[0]


@dataclass(frozen=True)
class SplitLaw(RationalLaw):
    """One law of the split ladder: the exact polynomial on k ≤ 1, on k > 1 F = P(y) or
    M = P(y)/k with y = sqrt(1 − 1/k²); ``num`` holds the coefficients of P in increasing powers
    of y − ``centre``, ``den`` is (1.0,), ``n`` the degree of P.  ``max_error`` bounds the max
    relative approximation error over k ∈ (1, ∞] (proved; attained near ``k_at_max``),
    ``float64_error`` is the measured evaluation error ``SPLIT_FLOAT64_REL``."""

    centre: float = 0.0

    _module = _split_gen
    float64_proved = False


_LADDER = tuple(RationalLaw(*row) for row in _gen.LAWS)
_SPLIT = tuple(SplitLaw(key, name, q, d, coeffs, (1.0,), err, kmax, SPLIT_FLOAT64_REL, proved=proved, centre=centre)
               for key, name, q, d, coeffs, err, kmax, centre, proved in _split_gen.LAWS)


def ladder(quantity: str) -> tuple[RationalLaw, ...]:
    """The committed laws for ``"force"`` or ``"moment"``, by increasing degree."""
    choice("quantity", quantity, ("force", "moment"))
    return tuple(r for r in _LADDER if r.quantity == quantity)


def split_ladder(quantity: str) -> tuple[SplitLaw, ...]:
    """The committed split laws for ``"force"`` or ``"moment"``, by increasing degree."""
    choice("quantity", quantity, ("force", "moment"))
    return tuple(r for r in _SPLIT if r.quantity == quantity)


def _exact(quantity: str) -> Callable:
    from .friction import force, moment

    return force if quantity == "force" else moment


@dataclass(frozen=True)
class Law:
    """A friction law chosen by :func:`law`: ``force(k)``, ``moment(k)`` (dimensionless, as in
    :func:`contensou_sym.numeric.force`), ``max_error`` (max relative error of the float64 values
    over k ∈ [0, ∞] of the quantities the tolerance was asked for: a rung's certified approximation
    error plus its ``float64_error``; plus 2^−1074 absolute where a value is subnormal), ``cost``
    (weighted operation
    count per value of those quantities, :mod:`contensou_sym.numeric.cost`), ``name``.  A quantity the tolerance was not asked for is
    evaluated by the exact law."""

    name: str
    max_error: float
    cost: int
    force_law: RationalLaw | None
    moment_law: RationalLaw | None

    @property
    def proved(self) -> bool:
        """Is ``max_error`` proved in full: every quantity by a rung whose approximation error and
        float64 error are both proved bounds (the exact law's float64 error is measured)?"""
        exact = any(part.endswith(" exact") for part in self.name.split(", "))
        rungs = [r for r in (self.force_law, self.moment_law) if r is not None]
        return not exact and all(r.proved and r.float64_proved for r in rungs)

    def force(self, k: Any) -> np.ndarray | np.float64:
        """F/(Nf) at k = v/(ε|ω|) (exact law (1.3) when ``force_law`` is None)."""
        return (self.force_law or _exact("force"))(k)

    def moment(self, k: Any) -> np.ndarray | np.float64:
        """M/(Nfε) at k (exact law (1.5) when ``moment_law`` is None)."""
        return (self.moment_law or _exact("moment"))(k)

    def force_and_moment(self, k: Any) -> tuple:
        """(F, M) at k, the same values as ``force(k)``, ``moment(k)`` up to rounding; in one pass
        (y = sqrt(1 − 1/k²) computed once) when both are split laws of a pair with a fused kernel
        (``_split_laws_generated.PAIRS``: every pair that :func:`law` picks)."""
        f, m = self.force_law, self.moment_law
        if isinstance(f, SplitLaw) and isinstance(m, SplitLaw) and (f.n, m.n) in _split_gen.PAIRS:
            F, M = _evaluate(_split_gen, f"friction_split_{f.n}_{m.n}", k, 2)
            return F, M
        return self.force(k), self.moment(k)


def exact_cost(quantity: str) -> int:
    """Weighted operation count per value of the exact law's kernel for ``quantity``."""
    return kernel_cost(quantity)


def total_error(r: RationalLaw) -> float:
    """Proved approximation error plus the float64 evaluation error of the rung's kernel."""
    return r.max_error + r.float64_error


def _cheapest(quantity: str, tol: float) -> RationalLaw | None:
    """The ladder or split law of least cost with max_error ≤ tol (ties: the lower degree, then
    the smaller error); None when the exact law costs no more (or nothing qualifies)."""
    ok = [r for r in ladder(quantity) + split_ladder(quantity) if total_error(r) <= tol]
    if not ok:
        return None
    best = min(ok, key=lambda r: (r.cost, r.n, r.max_error))
    return None if exact_cost(quantity) <= best.cost else best


def law(tol: float, quantity: str = "both") -> Law:
    """The cheapest friction law whose max relative error over k ∈ [0, ∞] (proved approximation
    error plus float64 evaluation error) is ≤ ``tol``.

    ``quantity`` is ``"force"``, ``"moment"`` or ``"both"`` (each quantity gets its own rung:
    ``max_error`` is then the larger error, ``cost`` the sum).  Candidates are the ladder's
    laws, the split laws and the exact law (error ``EXACT_MAX_REL``); ``tol`` must be a real number ≥
    ``EXACT_MAX_REL`` (below that nothing in float64 qualifies).
    """
    quantity = choice("quantity", quantity, QUANTITIES)
    tol = real("tol", tol, finite=False)  # a scalar (0-d arrays too), not bool, not NaN; inf: any law
    if tol < EXACT_MAX_REL:
        raise ValueError(f"tol must be >= {EXACT_MAX_REL:g} (the float64 accuracy of the exact law), got {tol!r}")
    names = ("force", "moment") if quantity == "both" else (quantity,)
    chosen = {q: _cheapest(q, tol) for q in names}
    errs, costs, parts = [], [], []
    for q in names:
        r = chosen[q]
        errs.append(EXACT_MAX_REL if r is None else total_error(r))
        costs.append(exact_cost(q) if r is None else r.cost)
        parts.append(f"{q} {'exact' if r is None else r.name}")
    return Law(", ".join(parts), max(errs), sum(costs), chosen.get("force"), chosen.get("moment"))
