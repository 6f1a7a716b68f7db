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
from ._validate import output_arrays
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


def _evaluate(module: Any, fname: str, k: Any, nout: int, out: Any = None) -> list:
    """The generated kernel ``fname`` of ``module`` at k (:func:`._kernels.evaluate`)."""
    return evaluate(k, getattr(module, f"{fname}_array"), nout, getattr(module, f"{fname}_loop"), out)


@dataclass(frozen=True)
class RationalLaw:
    """One law of the ladder for one quantity; ``max_error`` bounds its max relative error on
    k ∈ [0, ∞] (the law with exact coefficients; ``proved``: the bound is the upper end of a
    ball-arithmetic enclosure), attained near ``k_at_max``; ``float64_error`` bounds what the
    rounding of its float64 kernel adds to that (relative to the exact law; proved a priori,
    ``float64_proved``); :attr:`cost` its weighted operation count.

    The first rung is the fit (1.4), F = 3πk/(8 + 3πk) = (3π/8) t/(1 + (3π/8 − 1) t) in
    t = k/(1 + k); its bound is attained (to rounding) at ``k_at_max``:

    >>> r = ladder("force")[0]
    >>> r.name, r.num, r.den
    ('pade[1/1]', (1.1780972450961724,), (1.0, 0.17809724509617247))
    >>> print(r(1.0), 3 * np.pi / (8 + 3 * np.pi), r(0.0), r(np.inf))
    0.5408836762217907 0.5408836762217907 0.0 1.0
    >>> from contensou_sym.numeric.hertz import force
    >>> f"{r.max_error:.6f}", r.proved, f"{abs(r(r.k_at_max) / force(r.k_at_max) - 1):.6f}"
    ('0.391400', True, '0.391400')
    >>> out = np.empty(2)
    >>> r(np.array([0.5, 2.0]), out=out) is out, out
    (True, array([0.37069264, 0.70204349]))
    """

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

    def __call__(self, k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
        return _evaluate(self._module, self.key.replace(":", "_"), k, 1, out)[0]


@dataclass(frozen=True)
class SplitLaw(RationalLaw):
    """One law of the split ladder: the exact polynomial on k ≤ 1, on k > 1 F = P(y) or
    M = P(y)/k with y = sqrt(1 − 1/k²); ``num`` holds the coefficients of P in increasing powers
    of y − ``centre``, ``den`` is (1.0,), ``n`` the degree of P.  ``max_error`` bounds the max
    relative approximation error over k ∈ (1, ∞] (proved; attained near ``k_at_max``),
    ``float64_error`` is the measured evaluation error ``SPLIT_FLOAT64_REL``.

    >>> s = split_ladder("force")[3]
    >>> s.name, s.n, s.den, s.proved, s.float64_proved
    ('split[y^9]', 9, (1.0,), True, False)
    >>> from contensou_sym.numeric.hertz import force
    >>> k = np.array([0.0, 0.25, 0.5, 1.0])                 # k ≤ 1: the exact law's polynomial
    >>> np.array_equal(s(k), force(k))
    True
    >>> k = 1 + np.geomspace(1e-12, 1e6, 2001)              # k > 1: within the proved bound
    >>> err = np.max(np.abs(s(k) / force(k) - 1))
    >>> f"{s.max_error:.4e}", f"{err:.4e}", bool(err <= total_error(s))
    ('4.0281e-07', '4.0281e-07', True)
    """

    centre: float = 0.0

    _module = _split_gen
    float64_proved = False


_LADDER = tuple(RationalLaw(*row) for row in _gen.LAWS)
_SPLIT = tuple(SplitLaw(key, name, q, d, coeffs, (1.0,), err, kmax, SPLIT_FLOAT64_REL, proved=proved, centre=centre)
               for key, name, q, d, coeffs, err, kmax, centre, proved in _split_gen.LAWS)


def ladder(quantity: str) -> tuple[RationalLaw, ...]:
    """The committed laws for ``"force"`` or ``"moment"``, by increasing degree.

    >>> [r.name for r in ladder("force")][:4], len(ladder("force")), len(ladder("moment"))
    (['pade[1/1]', 'minimax[1/1]', 'pade[2/2]', 'minimax[2/2]'], 14, 13)
    >>> m = ladder("moment")[0]                                # the fit (1.6), 3π/(16 + 15πk)
    >>> print(m.name, m(0.0), 3 * np.pi / 16, m(1.0), 3 * np.pi / (16 + 15 * np.pi), m(np.inf))
    pade[0/1] 0.5890486225480862 0.5890486225480862 0.14930603912490537 0.14930603912490537 0.0
    >>> ladder("torque")
    Traceback (most recent call last):
        ...
    ValueError: quantity must be one of 'force', 'moment', got 'torque'
    """
    choice("quantity", quantity, ("force", "moment"))
    return tuple(r for r in _LADDER if r.quantity == quantity)


def split_ladder(quantity: str) -> tuple[SplitLaw, ...]:
    """The committed split laws for ``"force"`` or ``"moment"``, by increasing degree (6 to 23;
    the last ones' proved errors are below the float64 floor).

    >>> [(r.name, f"{r.max_error:.1e}") for r in split_ladder("force")[::6]]
    [('split[y^6]', '2.7e-04'), ('split[y^12]', '1.2e-09'), ('split[y^18]', '1.8e-14')]
    >>> split_ladder("moment")[-1].name, f"{split_ladder('moment')[-1].max_error:.1e}"
    ('split[y^23]', '3.7e-17')
    """
    choice("quantity", quantity, ("force", "moment"))
    return tuple(r for r in _SPLIT if r.quantity == quantity)


def _exact(quantity: str) -> Callable:
    from .hertz import force, moment

    return force if quantity == "force" else moment


@dataclass(frozen=True)
class Law:
    """A friction law chosen by :func:`law`: ``force(k)``, ``moment(k)`` (dimensionless, as in
    :func:`contensou_sym.numeric.force`), ``max_error`` (max relative error of the float64 values
    over k ∈ [0, ∞] of the quantities the tolerance was asked for: a rung's certified approximation
    error plus its ``float64_error``; plus 2^−1074 absolute where a value is subnormal), ``cost``
    (weighted operation
    count per value of those quantities, :mod:`contensou_sym.numeric.cost`), ``name``.  A quantity the tolerance was not asked for is
    evaluated by the exact law.

    >>> chosen = law(1e-6)
    >>> chosen.name, f"{chosen.max_error:.4g}", chosen.cost, chosen.proved     # split rungs: float64 error measured
    ('force split[y^9], moment split[y^10]', '4.224e-07', 98, False)
    >>> k = np.geomspace(1e-3, 1e3, 1001)
    >>> F, M = chosen.force_and_moment(k)                    # one pass: the values of .force, .moment
    >>> np.array_equal(F, chosen.force(k)), np.array_equal(M, chosen.moment(k))
    (True, True)
    >>> from contensou_sym.numeric.hertz import force, moment
    >>> float(np.max(np.abs(F / force(k) - 1))) <= chosen.max_error
    True
    >>> float(np.max(np.abs(M / moment(k) - 1))) <= chosen.max_error
    True
    >>> law(1e-3).name, law(1e-3).proved                     # ladder rungs: both errors proved
    ('force minimax[5/5], moment minimax[6/7]', True)
    """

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

    def force(self, k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
        """F/(Nf) at k = v/(ε|ω|) (exact law (1.3) when ``force_law`` is None); ``out`` as in
        :func:`contensou_sym.numeric.force`."""
        return (self.force_law or _exact("force"))(k, out=out)

    def moment(self, k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
        """M/(Nfε) at k (exact law (1.5) when ``moment_law`` is None)."""
        return (self.moment_law or _exact("moment"))(k, out=out)

    def force_and_moment(self, k: Any, *, out: tuple | None = None) -> tuple:
        """(F, M) at k, the same values as ``force(k)``, ``moment(k)`` up to rounding; in one pass
        (y = sqrt(1 − 1/k²) computed once) when both are split laws of a pair with a fused kernel
        (``_split_laws_generated.PAIRS``: every pair that :func:`law` picks), and by the exact
        law's fused kernel when both quantities are exact."""
        f, m = self.force_law, self.moment_law
        if isinstance(f, SplitLaw) and isinstance(m, SplitLaw) and (f.n, m.n) in _split_gen.PAIRS:
            F, M = _evaluate(_split_gen, f"friction_split_{f.n}_{m.n}", k, 2, out)
            return F, M
        if f is None and m is None:
            from .hertz import friction

            return friction(k, out=out)
        if out is not None:
            output_arrays(out, np.shape(k), 2)
            return self.force(k, out=out[0]), self.moment(k, out=out[1])
        return self.force(k), self.moment(k)


def exact_cost(quantity: str) -> int:
    """Weighted operation count per value of the exact law's kernel for ``quantity``.

    >>> exact_cost("force"), exact_cost("moment"), law(1e-15).cost
    (54, 72, 126)
    """
    return kernel_cost(quantity)


def total_error(r: RationalLaw) -> float:
    """Proved approximation error plus the float64 evaluation error of the rung's kernel.

    >>> r = ladder("force")[7]
    >>> r.name, f"{r.max_error:.4e}", f"{r.float64_error:.1e}", f"{total_error(r):.4e}"
    ('minimax[4/4]', '3.5774e-03', '6.8e-14', '3.5774e-03')
    >>> s = split_ladder("force")[-1]                          # degree 23: the rounding dominates
    >>> f"{s.max_error:.1e}", total_error(s) == s.float64_error + s.max_error, f"{total_error(s):.3e}"
    ('2.2e-18', True, '1.779e-15')
    """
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

    >>> law(1e-6).name, law(1e-2).name
    ('force split[y^9], moment split[y^10]', 'force minimax[4/4], moment minimax[3/4]')
    >>> law(1e-6, "force").name, law(1e-6, "force").cost, law(1e-6, "force").moment_law is None
    ('force split[y^9]', 47, True)

    At 1e-9 the first split rung good enough for the force (degree 13, cost 55) costs more than
    the exact force kernel (54); for the moment the split rung (degree 14, cost 59) costs less than
    the exact moment kernel (72, its leading term compensated), which only 1e-15 needs:

    >>> law(1e-9).name, law(1e-9, "moment").cost, exact_cost("moment")
    ('force exact, moment split[y^14]', 59, 72)
    >>> law(1e-15).name, law(1e-15).max_error == EXACT_MAX_REL
    ('force exact, moment exact', True)
    >>> law(1e-16)
    Traceback (most recent call last):
        ...
    ValueError: tol must be >= 1e-15 (the float64 accuracy of the exact law), got 1e-16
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
