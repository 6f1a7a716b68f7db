"""The cheapest model of the sphere's slip phase good to a tolerance: :func:`slip_model`.

"Model no more than a scene needs": for a tolerance on the slip time τ* and the largest
μ = ε/R of the scene, the cheapest method whose error against the sphere under the exact law
(1.3)/(1.5) is at most ``tol`` for every 0 < μ ≤ ``mu_max`` and all u_0, v_0 ≥ 0.  Candidates:

* ``small-mu order 0``: τ*_0 = 16u_0/(5μ) + 3πv_0/7 (the same for every law with M(0) = 3π/16,
  F(∞) = 1; exact on both axes);
* ``small-mu order 1``: τ*_0 + μu_0 Ψ(k_0), Ψ of the exact law (:func:`.asymptotics.psi`);
* ``Padé closed form``: the exact solution under the fits (1.4)/(1.6) (its bias against the exact
  law is its error);
* ``quadrature, <law>``: the similarity quadrature (:mod:`.similarity`) with a rational law of
  the ladder (:func:`contensou_sym.numeric.law`);
* ``quadrature, exact law``.

Two errors are bounded: the relative error of τ*, and that of the trajectory,
max_τ max(|u − u_exact|, |v − v_exact|)/max(u_0, v_0).  By the similarity (u, v, τ) → λ(u, v, τ)
both depend on μ and k_0 = v_0/(μu_0) only, so they are bounded by dense sweeps of (μ, k_0) and
both axes against the float64 exact-law quadrature (itself within 1e−13 in τ* and 1e−11 in the
trajectory of the mpmath reference: tests), made by :mod:`contensou_sym.model_choice` on the grid
of ``_slip_model_generated`` and kept in ``_slip_model_measured``.  The bound for μ ≤ μ_j is
1.25 × the largest error seen at μ ≤ μ_j, plus 1e−13: a *measured* bound (a sweep, not a proof);
below μ = 1e−4 every candidate's error falls like μ² or faster, so the bound at 1e−4 holds there
(tests check it).  ``cost`` is the deterministic operation count of :mod:`.cost` (worst case over
k_0), never a timing.

A model's τ* and its trajectory are each the cheapest candidate within ``tol``: the small-μ models
give τ* to high order, but their trajectory is the composite of order 0
(:func:`.asymptotics.trajectory_asymptotic`), whose error is O(μ²), so a tight ``tol`` draws the
trajectory from a quadrature.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

import numpy as np

from ..base.args import real
from . import _slip_model_generated as _gen
from . import _slip_model_measured as _measured
from ._validate import as_float_array

__all__ = ["SlipModel", "slip_model", "candidates", "bound", "EXACT_BOUND", "EXACT_TRAJECTORY_BOUND",
           "SCALAR_TRAJECTORIES", "MU_GRID"]

#: the μ of the bounds: bound(key, what, j) holds for 0 < μ ≤ MU_GRID[j]
MU_GRID = _gen.MU_GRID

#: Bound of the float64 exact-law quadrature's relative error in τ* (measured ≤ 2e−14 against the
#: mpmath reference and against itself with 32 nodes per panel: tests).
EXACT_BOUND = 1e-13
#: Bound of its trajectory error max(|Δu|, |Δv|)/max(u_0, v_0) (measured against the mpmath
#: reference: tests).
EXACT_TRAJECTORY_BOUND = 1e-11
#: the candidates whose trajectory takes scalar μ, u_0, v_0 (τ an array)
SCALAR_TRAJECTORIES = frozenset({"order0", "order1"})


@dataclass(frozen=True)
class SlipModel:
    """A method for the slip phase with its measured error bounds and its cost.

    ``max_error`` bounds |τ*_model − τ*_exact|/τ*_exact for 0 < μ ≤ ``mu_max`` and all u_0, v_0 ≥ 0;
    ``cost`` is operations per τ* (:mod:`.cost`); ``bound`` says how ``max_error`` was obtained.
    :meth:`trajectory` is the candidate ``trajectory_key`` (the cheapest whose trajectory is within
    the tolerance), with error max_τ max(|Δu|, |Δv|)/max(u_0, v_0) ≤ ``trajectory_error``.

    >>> model = slip_model(1e-3, mu_max=0.01)
    >>> model.name, model.cost, model.max_error <= 1e-3
    ('small-mu order 0', 7, True)
    >>> print(f"{float(model.stop_time(0.01, 1.0, 1.0)):.10f}")      # 16u_0/(5μ) + 3πv_0/7
    321.3463968515
    >>> model.stop_time(0.5, 1.0, 1.0)
    Traceback (most recent call last):
        ...
    ValueError: mu must be at most mu_max = 0.01 for this model, got max 0.5
    """

    name: str
    key: str
    max_error: float
    cost: int
    mu_max: float
    bound: str
    trajectory_key: str
    trajectory_error: float
    _stop: Callable
    _trajectory: Callable

    def _check_mu(self, mu) -> None:
        m = as_float_array("mu", mu, check_values=False)  # type and shape; NaN etc.: the model's checks
        if np.any(m > self.mu_max):
            raise ValueError(f"mu must be at most mu_max = {self.mu_max!r} for this model, got max {float(m.max())!r}")

    def stop_time(self, mu, u0, v0):
        """τ* by this model (μ ≤ ``mu_max``)."""
        self._check_mu(mu)
        return self._stop(mu, u0, v0)

    def trajectory(self, mu, u0, v0, tau):
        """(u, v) at τ by the model ``trajectory_key`` (scalars μ, u_0, v_0 for the small-μ models)."""
        self._check_mu(mu)
        return self._trajectory(mu, u0, v0, tau)


def _ladder_law(force_key: str, moment_key: str):
    from .laws import Law, ladder, total_error

    f = next(r for r in ladder("force") if r.key == force_key)
    m = next(r for r in ladder("moment") if r.key == moment_key)
    return Law(f"force {f.name}, moment {m.name}", max(total_error(f), total_error(m)), None, f, m)


@lru_cache(maxsize=None)
def candidates(ladder: tuple[tuple[str, str], ...] | None = None) -> tuple[tuple[str, str, Callable, Callable, int], ...]:
    """(key, name, stop_time, trajectory, cost) of every candidate; ``ladder`` the (force key,
    moment key) pairs of the rational laws (default: the swept ones, ``_gen.LADDER``).

    >>> [(key, cost) for key, name, stop, trajectory, cost in candidates()][:2]
    [('order0', 7), ('order1', ...)]
    """
    from . import asymptotics as A
    from . import sphere as S
    from .cost import WEIGHTS, kernel_cost, op_count
    from .laws import RationalLaw
    from .similarity import quadrature_cost

    def composite0(mu, u0, v0, tau):
        return A.trajectory_asymptotic(mu, u0, v0, tau, order=0)

    flop, div, tr = WEIGHTS["flop"], WEIGHTS["div"], WEIGHTS["transcendental"]
    order0 = 3 * flop + div
    psi_big = WEIGHTS["sqrt"] + 2 * div + tr + 3 * (len(A.PSI_CHEBYSHEV) - 1) + 6 * flop
    order1 = order0 + div + 3 * flop + max(op_count(A.psi_small), psi_big)
    out = [("order0", "small-mu order 0", lambda m, u, v: A.stop_time_asymptotic(m, u, v, order=0), composite0, order0),
           ("order1", "small-mu order 1 (exact law)",
            lambda m, u, v: A.stop_time_asymptotic(m, u, v, order=1, law="exact"), composite0, order1),
           ("pade", "Padé closed form", lambda m, u, v: S.stop_time(m, u, v, law="pade"),
            lambda m, u, v, t: S.trajectory(m, u, v, t, law="pade"), S.closed_form_cost())]
    for fk, mk in (_gen.LADDER if ladder is None else ladder):
        law = _ladder_law(fk, mk)
        ops = sum(_rational_ops(r) for r in (law.force_law, law.moment_law) if isinstance(r, RationalLaw))
        out.append((f"quadrature:{fk}+{mk}", f"quadrature, {law.name}",
                    lambda m, u, v, _l=law: S.stop_time(m, u, v, law=_l),
                    lambda m, u, v, t, _l=law: S.trajectory(m, u, v, t, law=_l), quadrature_cost(ops)))
    out.append(("exact", "quadrature, exact law", lambda m, u, v: S.stop_time(m, u, v, law="exact"),
                lambda m, u, v, t: S.trajectory(m, u, v, t, law="exact"), quadrature_cost(kernel_cost("friction"))))
    return tuple(out)


def _rational_ops(r) -> int:
    from . import _laws_generated
    from .cost import op_count

    return op_count(getattr(_laws_generated, r.key.replace(":", "_") + "_array"))


def _real(name: str, value) -> float:
    """A real scalar (Python or NumPy number, 0-d array; not bool, not NaN; inf allowed)."""
    return real(name, value, finite=False)


def slip_model(tol: float, mu_max: float = 1.0) -> SlipModel:
    """The cheapest slip-phase model whose τ* is within ``tol`` (relative) of the exact law's for
    every 0 < μ ≤ ``mu_max`` and all u_0, v_0 ≥ 0 (see the module docstring for the candidates and
    how their bounds are measured).  Ties in cost go to the smaller error.

    ``tol`` must be ≥ 1e−13 (the exact-law quadrature's own bound), ``mu_max`` in (0, 1].

    >>> slip_model(1e-3, mu_max=0.01).key, slip_model(1e-12, mu_max=0.1).key
    ('order0', 'exact')
    >>> slip_model(1e-20)
    Traceback (most recent call last):
        ...
    ValueError: tol must be >= 1e-13 (the float64 exact-law quadrature's bound), got 1e-20
    """
    tol, mu_max = _real("tol", tol), _real("mu_max", mu_max)
    if not tol >= EXACT_BOUND:
        raise ValueError(f"tol must be >= {EXACT_BOUND:g} (the float64 exact-law quadrature's bound), got {tol!r}")
    if not 0 < mu_max <= 1:
        raise ValueError(f"mu_max must be in (0, 1] (μ = ε/R), got {mu_max!r}")
    j = int(np.searchsorted(_gen.MU_GRID, mu_max * (1 - 1e-12)))   # first grid μ ≥ mu_max
    table = candidates()
    stop = _cheapest(table, "stop_time", j, tol)
    traj = _cheapest(table, "trajectory", j, tol)
    key, name, _s, _t, cost = stop
    how = ("tests against the mpmath reference" if key == "exact" else
           f"measured: dense (μ, k0) sweep against the exact-law quadrature, μ ≤ {_gen.MU_GRID[j]:.3g}")
    return SlipModel(name, key, bound(key, "stop_time", j), int(cost), mu_max, how,
                     traj[0], bound(traj[0], "trajectory", j), stop[2], traj[3])


def bound(key: str, what: str, j: int) -> float:
    """The bound of candidate ``key``'s error in ``what`` ("stop_time" or "trajectory") for
    0 < μ ≤ MU_GRID[j].

    >>> bound("exact", "stop_time", 0), bound("exact", "trajectory", 0)
    (1e-13, 1e-11)
    >>> bound("order0", "stop_time", 16) < 1e-3                       # μ ≤ MU_GRID[16] = 0.01
    True
    """
    if key == "exact":
        return EXACT_BOUND if what == "stop_time" else EXACT_TRAJECTORY_BOUND
    return float({"stop_time": _measured.STOP_TIME, "trajectory": _measured.TRAJECTORY}[what][key][j])


def _cheapest(table, what: str, j: int, tol: float):
    """The cheapest candidate whose ``what`` bound is ≤ tol (ties: the smaller bound); the
    exact-law quadrature if none is."""
    within = [c for c in table if bound(c[0], what, j) <= tol]
    return min(within, key=lambda c: (c[4], bound(c[0], what, j))) if within else table[-1]
