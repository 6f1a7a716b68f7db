"""Checks of the sphere under the exact law (1.3)/(1.5) in float64, and of the slip models.

The float64 similarity quadrature (:mod:`contensou_sym.numeric.similarity`) against the mpmath
reference (:func:`contensou_sym.reference.stop_time` with ``law="exact"``: its own first-principles
F and M, its own integrator); its machinery against the ₂F₁ closed form on the Padé law; and the
bounds of :func:`contensou_sym.numeric.slip_model` on a sweep other than the one that made them.
"""

from __future__ import annotations

import numpy as np

from ... import reference
from ...numeric import laws
from ...numeric import sphere as ns
from ...numeric import slip_models as sm
from ..verify import check, passed

_EQ = "(2.6) under (1.3)/(1.5)"


@check("float64 exact-law tau*, (u, v)(tau) vs the mpmath reference (1e-12, 1e-11)", _EQ, "2")
def exact_law_vs_reference():
    worst_t, worst_uv = 0.0, 0.0
    for m_, u_, v_ in ((0.1, 1.0, 1.0), (1e-4, 1.0, 1e3), (1.0, 1e3, 1e-3), (0.3, 1.0, 0.3)):
        ref = reference.stop_time(m_, u_, v_, law="exact", dps=20)
        worst_t = max(worst_t, float(abs(ns.stop_time(m_, u_, v_) - ref) / ref))
    T = ns.stop_time(0.3, 1.0, 0.3)
    for t in (0.1 * T, 0.5 * T):
        U, V = ns.trajectory(0.3, 1.0, 0.3, t)
        ru, rv = reference.trajectory(0.3, 1.0, 0.3, float(t), law="exact", dps=20)
        worst_uv = max(worst_uv, float(abs(U - ru) / ru), float(abs(V - rv) / rv))
    return passed(worst_t <= 1e-12 and worst_uv <= 1e-11,
                  f"worst relative error τ* {worst_t:.1e} (4 points), u, v {worst_uv:.1e} (μ = 0.3, k₀ = 1)")


@check("the same quadrature on the Pade law = the 2F1 closed form", _EQ, "2")
def quadrature_on_pade_law():
    rng = np.random.default_rng(3)
    n = 2000
    mu = 10 ** rng.uniform(-4, 0, n)
    u0 = 10 ** rng.uniform(-3, 3, n)
    v0 = u0 * 10 ** rng.uniform(-12, 20, n)
    pade = laws.Law("pade", 0.5, None, laws.ladder("force")[0], laws.ladder("moment")[0])
    err = float(np.max(np.abs(ns.stop_time(mu, u0, v0, law=pade) / ns.stop_time(mu, u0, v0, law="pade") - 1)))
    return passed(err <= 5e-14, f"max relative difference {err:.1e} over {n} random (μ, u₀, v₀), k₀ up to 1e24")


@check("slip_model bounds hold on an independent sweep", _EQ, "2")
def slip_model_bounds():
    rng = np.random.default_rng(99)
    worst = 0.0
    for mu_max in (0.01, 0.3):
        n = 800
        mu = mu_max * 10 ** rng.uniform(-2, 0, n)
        u0 = 10 ** rng.uniform(-3, 3, n)
        v0 = u0 * 10 ** rng.uniform(-10, 12, n)
        exact = ns.stop_time(mu, u0, v0)
        j = int(np.searchsorted(sm.MU_GRID, mu_max * (1 - 1e-12)))
        for key, _name, stop, _t, _c in sm.candidates():
            if key == "exact":
                continue
            ratio = float(np.max(np.abs(np.asarray(stop(mu, u0, v0)) / exact - 1)) / sm.bound(key, "stop_time", j))
            worst = max(worst, ratio)
    chosen = [sm.slip_model(10.0 ** -e, 0.05).name for e in (1, 4, 12)]
    return passed(worst <= 1, f"largest error/bound {worst:.2f}; at μ_max = 0.05, tol 1e-1, 1e-4, 1e-12: "
                              + "; ".join(chosen))
