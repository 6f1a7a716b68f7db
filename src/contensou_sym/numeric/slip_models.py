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

The error is the relative error of τ*.  By the similarity (u, v, τ) → λ(u, v, τ) it depends on
μ and k_0 = v_0/(μu_0) only, so it is certified by a dense sweep of (μ, k_0) — 33 values of μ in
[1e−4, 1], 161 of k_0 in [1e−6, 1e14] and both axes — against the float64 exact-law quadrature
(itself within 1e−13 of the mpmath reference: tests), generated into ``_slip_model_generated``
by :mod:`contensou_sym.model_choice`.  The bound for μ ≤ μ_j is 1.25 × the largest error seen
at μ ≤ μ_j, plus 1e−13; below μ = 1e−4 every candidate's error falls like μ² or faster, so the
bound at 1e−4 holds there (tests check it).  ``cost`` is the deterministic operation count of
:mod:`.cost` (worst case over k_0), never a timing.

The trajectory of the small-μ models is the composite of order 0
(:func:`.asymptotics.trajectory_asymptotic`): its error is O(μ²) (not covered by ``max_error``,
which is about τ*).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

import numpy as np

from .._args import real
from . import _slip_model_generated as _gen
from ._validate import as_float_array

__all__ = ["SlipModel", "slip_model", "candidates", "EXACT_BOUND"]

#: Bound of the float64 exact-law quadrature's relative error in τ* (measured ≤ 2e−14 against the
#: mpmath reference and against itself with 32 nodes per panel: tests).
EXACT_BOUND = 1e-13


@dataclass(frozen=True)
class SlipModel:
    """A method for the slip phase with its certified error bound and its cost.

    ``max_error`` bounds |τ*_model − τ*_exact|/τ*_exact for 0 < μ ≤ ``mu_max`` and all u_0, v_0 ≥ 0;
    ``cost`` is operations per τ* (:mod:`.cost`); ``bound`` says how ``max_error`` was obtained.
    """

    name: str
    key: str
    max_error: float
    cost: int
    mu_max: float
    bound: str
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
        """(u, v) at τ by this model (scalars μ, u_0, v_0 for the small-μ models)."""
        self._check_mu(mu)
        return self._trajectory(mu, u0, v0, tau)


def _ladder_law(force_key: str, moment_key: str):
    from .laws import Law, ladder

    f = next(r for r in ladder("force") if r.key == force_key)
    m = next(r for r in ladder("moment") if r.key == moment_key)
    return Law(f"force {f.name}, moment {m.name}", max(f.max_error, m.max_error), None, f, m)


@lru_cache(maxsize=None)
def candidates(ladder: tuple[tuple[str, str], ...] | None = None) -> tuple[tuple[str, str, Callable, Callable, int], ...]:
    """(key, name, stop_time, trajectory, cost) of every candidate; ``ladder`` the (force key,
    moment key) pairs of the rational laws (default: the swept ones, ``_gen.LADDER``)."""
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
    how their bounds are certified).  Ties in cost go to the smaller error.

    ``tol`` must be ≥ 1e−13 (the exact-law quadrature's own bound), ``mu_max`` in (0, 1].
    """
    tol, mu_max = _real("tol", tol), _real("mu_max", mu_max)
    if not tol >= EXACT_BOUND:
        raise ValueError(f"tol must be >= {EXACT_BOUND:g} (the float64 exact-law quadrature's bound), got {tol!r}")
    if not 0 < mu_max <= 1:
        raise ValueError(f"mu_max must be in (0, 1] (μ = ε/R), got {mu_max!r}")
    j = int(np.searchsorted(_gen.MU_GRID, mu_max * (1 - 1e-12)))   # first grid μ ≥ mu_max
    best = None
    for key, name, stop, traj, cost in candidates():
        err = EXACT_BOUND if key == "exact" else _gen.BOUNDS[key][j]
        if err <= tol and (best is None or (cost, err) < (best[4], best[2])):
            how = ("tests against the mpmath reference" if key == "exact" else
                   f"dense (μ, k0) sweep against the exact-law quadrature, μ ≤ {_gen.MU_GRID[j]:.3g}")
            best = (key, name, err, how, cost, stop, traj)
    key, name, err, how, cost, stop, traj = best
    return SlipModel(name, key, float(err), int(cost), mu_max, how, stop, traj)
