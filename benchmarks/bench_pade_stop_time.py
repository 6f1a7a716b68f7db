"""Benchmark: the Padé-law slip time ``numeric.stop_time(..., law="pade")`` per value, as ratios to
the two baselines of ``contensou_sym.bench_baselines`` (``np.arcsin`` on an array of the same size,
the reference loop on as many values) in the same run, before and after the ₂F₁ evaluator.

Run on demand (never in the unit tests):

    PYTHONPATH=src .venv/bin/python benchmarks/bench_pade_stop_time.py [--n 10000] [--rounds 15]
    CONTENSOU_SYM_NO_NUMBA=1 PYTHONPATH=src .venv/bin/python benchmarks/bench_pade_stop_time.py

"after" is ``numeric.stop_time(law="pade")``: T(q) with ₂F₁(1, e; 1 + s; −bq/a) from
:mod:`contensou_sym.numeric.hypergeometric`.  "before" is the former path, rebuilt here from the
same module's pieces: the three-piece quadrature of the time integrand in ln ζ (series in ζ,
2×16-point Gauss–Legendre, series in 1/ζ; ``sphere._integral`` over (−∞, ln ζ_0]), which the
trajectories still use.  Batches: μ per value log-uniform in [1e-4, 1], and one μ = 0.3; u0, v0
log-uniform in [1e-3, 1e3] (k0 from ~1e-6 to ~1e10).  Medians over interleaved rounds
(:func:`contensou_sym.bench.interleaved_times`); the accuracy of both against the ₂F₁ closed form
of ``similarity.stop_time`` at 30 digits is printed for 200 values of the first batch.
"""

from __future__ import annotations

import argparse

import numpy as np

from contensou_sym import bench_baselines as bb
from contensou_sym.bench import interleaved_times
from contensou_sym.numeric import sphere as ns
from contensou_sym.numeric._kernels import BACKEND


def before(mu, u0, v0):
    """The quadrature path of τ* (the code of ``sphere`` before the ₂F₁ evaluator)."""
    mu_, u0_, v0_ = ns._inputs(mu, u0, v0)
    E, us, vs = ns._scaled(u0_, v0_)
    inside, orb, lz0, tb = ns._interior(mu_, us, vs)
    full = ns._integral(orb, tb, lz0, np.full_like(lz0, -np.inf), lz0, np.full_like(lz0, np.inf))
    on_axes = np.where(us == 0, 3 * np.pi * vs / 7, 16 * us / (5 * mu_))
    return np.ldexp(np.where(inside, full, on_axes), E)


def after(mu, u0, v0):
    return ns.stop_time(mu, u0, v0, law="pade")


def accuracy(mu, u0, v0, m: int = 200) -> dict[str, float]:
    import mpmath as mp
    import sympy as sp

    from contensou_sym import similarity

    expr = similarity.stop_time()
    syms = sorted(expr.free_symbols, key=str)
    f = sp.lambdify(syms, expr, "mpmath")
    names = [str(x) for x in syms]
    idx = np.linspace(0, mu.size - 1, m).astype(int)
    got = {"before": before(mu[idx], u0[idx], v0[idx]), "after": after(mu[idx], u0[idx], v0[idx])}
    worst = {k: 0.0 for k in got}
    with mp.workdps(30):
        for j, i in enumerate(idx):
            args = {"mu": mp.mpf(mu[i]), "u_0": mp.mpf(u0[i]), "v_0": mp.mpf(v0[i])}
            ref = f(*[args[k] for k in names])
            for k, g in got.items():
                worst[k] = max(worst[k], float(abs(g[j] - ref) / ref))
    return worst


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=10_000, help="batch size (default 1e4)")
    ap.add_argument("--rounds", type=int, default=15)
    ap.add_argument("--no-accuracy", action="store_true")
    args = ap.parse_args(argv)
    rng = np.random.default_rng(2)
    n = args.n
    u0 = 10 ** rng.uniform(-3, 3, n)
    v0 = 10 ** rng.uniform(-3, 3, n)
    x = rng.uniform(-1, 1, n)
    batches = {"mu per value": 10 ** rng.uniform(-4, 0, n), "one mu = 0.3": np.full(n, 0.3)}
    print(bb.machine_sentence())
    print(f"\nbatch {n}, medians of {args.rounds} interleaved rounds (the baselines: {max(1, 200_000 // n)} calls "
          "a round)\n")
    print(f"| batch | stop_time | ns/value | {' | '.join(bb.RATIO_COLUMNS)} | np.arcsin ns/value | ref. loop ns/value |")
    print("|---|---|---|---|---|---|---|")
    for label, mu in batches.items():
        fns = {**bb.baseline_functions(n, x), "before": lambda: before(mu, u0, v0),
               "after": lambda: after(mu, u0, v0)}
        # the baselines warm: enough calls a round for ~1 ms, not one call after a slow method
        times = interleaved_times(fns, args.rounds, reps={b: max(1, 200_000 // n) for b in bb.BASELINES})
        ns = {k: float(np.median(v)) / n * 1e9 for k, v in times.items()}
        for k in ("before", "after"):
            print(f"| {label} | {k} | {ns[k]:.0f} | {bb.ratio_cells(ns[k], ns, '.0f')} | {ns['np.arcsin']:.3g} "
                  f"| {ns.get('reference loop', float('nan')):.3g} |")
    if not args.no_accuracy:
        worst = accuracy(batches["mu per value"], u0, v0)
        print("max relative error vs the 2F1 closed form (30 digits): "
              + ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
