"""Accuracy of the float64 exact-law sphere against the mpmath reference (run on demand, ~2-4 min).

    .venv/bin/python benchmarks/bench_exact_accuracy.py

40 random (μ, u0, v0) with μ log-uniform in [1e-4, 1], u0, v0 in [1e-3, 1e3], the four corners and
both axes: the worst relative error of τ*, of u(τ), v(τ) at τ/τ* = 1e-6, 1/4, 1/2, 3/4, 0.99 where
the condition number κ = τ*|du/dτ|/u (resp. v) is below 1e3, and the worst error/(κ ε) overall.
"""
import time

import numpy as np

import contensou_sym.numeric as cn
from contensou_sym import reference as ref
rng = np.random.default_rng(123)
n = 40
mu = 10**rng.uniform(-4, 0, n); u0 = 10**rng.uniform(-3, 3, n); v0 = 10**rng.uniform(-3, 3, n)
pts = list(zip(mu, u0, v0)) + [(1e-4, 1e-3, 1e3), (1e-4, 1e3, 1e-3), (1.0, 1e-3, 1e3), (1.0, 1e3, 1e-3), (0.3, 0.0, 2.0), (0.3, 2.0, 0.0)]
worst_t = 0; worst_uv = 0; worst_ratio = 0
t0 = time.time()
for m, u, v in pts:
    r = ref.stop_time(m, u, v, law="exact", dps=20)
    t = cn.stop_time(m, u, v)
    e = float(abs(t - r) / r) if r else 0.0
    worst_t = max(worst_t, e)
    if u > 0 and v > 0:
        for f in (1e-6, 0.25, 0.5, 0.75, 0.99):
            tau = f * t
            U, V = cn.trajectory(m, u, v, tau)
            ru, rv = ref.trajectory(m, u, v, float(tau), law="exact", dps=20)
            k = V / (m * U) if U > 0 else 0
            F, M = cn.friction(k) if U > 0 else (1.0, 0.0)
            for num, rr, rate in ((U, ru, 5 * m / (3 * np.pi) * M), (V, rv, 7 / (3 * np.pi) * F)):
                if rr < 1e-290: continue
                err = float(abs(num - rr) / rr)
                kap = t * rate / float(rr)
                worst_uv = max(worst_uv, err if kap < 1e3 else 0)
                worst_ratio = max(worst_ratio, err / (max(kap, 1) * 2.2e-16))
print(f"points {len(pts)}; worst tau* rel err {worst_t:.2e}; worst u,v rel err where kappa<1e3 {worst_uv:.2e}; worst err/(kappa eps) {worst_ratio:.2f}; {time.time()-t0:.0f}s")
