"""Benchmark: the exact slip time of the sphere vs SciPy's ODE solvers on (2.6); exact vs Padé law.

Run on demand (never in the unit tests):

    .venv/bin/python benchmarks/bench_sphere.py [--quick] [--out benchmarks/out]

1. Peers.  scipy.integrate.solve_ivp with RK45, DOP853, Radau, BDF, LSODA at rtol 1e-6 … 1e-12
   (atol = rtol · 1e-6, the speeds being O(1)) on (2.6) from u0 = v0 = 1, μ ∈ {0.3, 0.1, 0.01, 0.001},
   with a terminal event at u = 0 (the end of slip: u → 0 linearly while v is already ~0); a solver
   that never crosses u = 0 stalls at the stop (the right-hand side jumps there), and its last time
   is taken as its τ* ("stall").  Error
   in τ* against ``numeric.stop_time`` (itself within 1e-15 of the mpmath reference, checked here),
   right-hand-side evaluations, wall time.  Solvers are capped at 300 000 evaluations ("cap").
   A second run without the event shows what happens past τ* (the right-hand side is 0/0 at u = v = 0).
2. The exact law (1.3)/(1.5) against the Padé fits: τ*_exact/τ*_Padé − 1 over μ and k0 = v0/(μu0),
   and u at the end of the slip phase (k = 1e-3 on the orbit), from the quadratures of
   :func:`contensou_sym.similarity.law_stop_time`, :func:`law_orbit`.

Writes ``sphere_peers.md``, ``sphere_peers.png`` (cost against error) and ``sphere_law_table.md``.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from contensou_sym import reference
from contensou_sym.numeric import sphere as ns

METHODS = ("RK45", "DOP853", "Radau", "BDF", "LSODA")
CAP = 300_000


class _Capped(Exception):
    pass


def _rhs_factory(mu: float):
    count = [0]

    def rhs(t, y):
        count[0] += 1
        if count[0] > CAP:
            raise _Capped
        u, v = y
        return [-5 * mu**2 * u / (16 * mu * abs(u) + 15 * np.pi * v), -7 * v / (8 * mu * abs(u) + 3 * np.pi * v)]

    return rhs, count


def solve(method: str, mu: float, rtol: float, event: bool = True, t_end: float | None = None):
    from scipy.integrate import solve_ivp

    rhs, count = _rhs_factory(mu)
    T = ns.stop_time(mu, 1.0, 1.0)

    def hit(t, y):
        return y[0]

    hit.terminal, hit.direction = True, -1
    t0 = time.perf_counter()
    try:
        with np.errstate(all="ignore"):
            sol = solve_ivp(rhs, (0, t_end or 2 * T), [1.0, 1.0], method=method, rtol=rtol, atol=rtol * 1e-6,
                            events=hit if event else None)
        wall = time.perf_counter() - t0
    except _Capped:
        return dict(status="cap", nfev=CAP, wall=time.perf_counter() - t0, err=np.nan)
    except ValueError:  # the event's root finder: dense output does not bracket u = 0 (chattering at u ≈ 0)
        return dict(status="event root failed", nfev=count[0], wall=time.perf_counter() - t0, err=np.nan)
    if event:
        if sol.t_events[0].size:
            err = abs(sol.t_events[0][0] - T) / T
            return dict(status="event", nfev=count[0], wall=wall, err=err)
        # no crossing: u → 0 while the right-hand side jumps at u = 0 (sign(u)); the solver stalls
        # there ("required step size is less than spacing"); its last time is its estimate of τ*
        if sol.status == -1:
            return dict(status="stall", nfev=count[0], wall=wall, err=abs(sol.t[-1] - T) / T)
        # reached t_end: u went through 0 and back (chattering) without a detected crossing
        return dict(status="missed stop", nfev=count[0], wall=wall, err=np.nan)
    return dict(status=sol.message[:40], nfev=count[0], wall=wall, vmin=float(np.nanmin(sol.y[1])),
                umin=float(np.nanmin(sol.y[0])), nan=bool(np.isnan(sol.y).any()), t_last=float(sol.t[-1]) / T)


def exact_timing(n: int = 10_000, repeat: int = 5):
    rng = np.random.default_rng(0)
    mu = 10 ** rng.uniform(-4, 0, n)
    u0, v0 = 10 ** rng.uniform(-3, 3, n), 10 ** rng.uniform(-3, 3, n)
    x = rng.uniform(0, 1, n)
    best, base = np.inf, np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        ns.stop_time(mu, u0, v0)
        best = min(best, time.perf_counter() - t0)
        t0 = time.perf_counter()
        np.arcsin(x)
        base = min(base, time.perf_counter() - t0)
    return best / n, best / base


def peers(mus, rtols, out_dir: str) -> list[dict]:
    rows = []
    for mu in mus:
        T = ns.stop_time(mu, 1.0, 1.0)
        ref = reference.stop_time(mu, 1.0, 1.0, dps=30)
        exact_err = float(abs(T - ref) / ref)
        t0 = time.perf_counter()
        for _ in range(1000):
            ns.stop_time(mu, 1.0, 1.0)
        t_exact = (time.perf_counter() - t0) / 1000
        rows.append(dict(mu=mu, method="exact (numeric.stop_time)", rtol=np.nan, status="closed form", nfev=0,
                         wall=t_exact, err=exact_err))
        for method in METHODS:
            for rtol in rtols:
                r = solve(method, mu, rtol)
                r.update(mu=mu, method=method, rtol=rtol)
                rows.append(r)
                print(f"mu={mu:<6g} {method:<7s} rtol={rtol:.0e}  {r['status']:<10s} nfev={r['nfev']:>7d} "
                      f"wall={r['wall'] * 1e3:9.2f} ms  err={r['err']:.2e}", flush=True)
    return rows


def past_the_stop(mus) -> list[str]:
    lines = ["| μ | method | message | min v | min u | NaN | last t/τ* |", "|---|---|---|---|---|---|---|"]
    for mu in mus:
        T = ns.stop_time(mu, 1.0, 1.0)
        for method in ("RK45", "LSODA"):
            r = solve(method, mu, 1e-8, event=False, t_end=1.5 * T)
            if r["status"] == "cap":
                lines.append(f"| {mu:g} | {method} | capped at {CAP} evaluations | | | | |")
                continue
            lines.append(f"| {mu:g} | {method} | {r['status']} | {r['vmin']:.3g} | {r['umin']:.3g} | {r['nan']} | "
                         f"{r['t_last']:.3f} |")
    return lines


def write_peers(rows, lines_past, per_tau, ratio, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    md = ["# Slip time of the sphere: exact solution vs SciPy solve_ivp on (2.6)", "",
          f"u0 = v0 = 1. Exact: `numeric.stop_time`, batch of 1e4 random (μ, u0, v0): {per_tau * 1e6:.2f} µs per τ* "
          f"({ratio:.0f}× np.arcsin on the same batch); single-call times below include the Python overhead.", "",
          "| μ | method | rtol | status | RHS evals | wall [ms] | rel. error of τ* |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        rt = "" if np.isnan(r["rtol"]) else f"{r['rtol']:.0e}"
        md.append(f"| {r['mu']:g} | {r['method']} | {rt} | {r['status']} | {r['nfev']} | {r['wall'] * 1e3:.3f} | "
                  f"{r['err']:.2e} |")
    md += ["", "## Without the terminal event, to 1.5 τ* (rtol 1e-8)", ""] + lines_past
    best = {}
    for r in rows:
        if r["method"].startswith("exact") or not np.isfinite(r["err"]):
            continue
        key = r["mu"]
        if key not in best or (r["err"], r["wall"]) < (best[key]["err"], best[key]["wall"]):
            best[key] = r
    md += ["", "## Best SciPy result per μ (smallest error)", "", "| μ | method | rtol | error | wall [ms] | exact error | exact wall [ms] |",
           "|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["method"].startswith("exact") and r["mu"] in best:
            b = best[r["mu"]]
            md.append(f"| {r['mu']:g} | {b['method']} | {b['rtol']:.0e} | {b['err']:.2e} | {b['wall'] * 1e3:.2f} | "
                      f"{r['err']:.2e} | {r['wall'] * 1e3:.4f} |")
    with open(os.path.join(out_dir, "sphere_peers.md"), "w", encoding="utf-8") as fh:
        fh.write("\n".join(md) + "\n")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    mus = sorted({r["mu"] for r in rows}, reverse=True)
    fig, axes = plt.subplots(1, len(mus), figsize=(4.2 * len(mus), 3.8), constrained_layout=True, sharey=True)
    for ax, mu in zip(np.atleast_1d(axes), mus):
        for j, method in enumerate(METHODS):
            pts = [(r["wall"], r["err"]) for r in rows if r["mu"] == mu and r["method"] == method
                   and np.isfinite(r["err"])]
            w, e = zip(*pts) if pts else ((), ())
            ax.loglog(w, np.maximum(e, 1e-17), "o-", color=f"C{j}", ms=4,
                      label=method if pts else f"{method} (no τ*: capped or missed)")
        ex = [r for r in rows if r["mu"] == mu and r["method"].startswith("exact")][0]
        ax.loglog([per_tau], [max(ex["err"], 1e-17)], "k*", ms=12, label="exact, per τ* in a 1e4 batch")
        ax.loglog([ex["wall"]], [max(ex["err"], 1e-17)], "k^", ms=8, label="exact, one call")
        ax.set_title(f"μ = {mu:g}")
        ax.set_xlabel("wall time per τ* [s]")
    np.atleast_1d(axes)[0].set_ylabel("relative error of τ*")
    np.atleast_1d(axes)[-1].legend(fontsize=7)
    fig.savefig(os.path.join(out_dir, "sphere_peers.png"), dpi=120)
    plt.close(fig)


def law_table(mus, k0s, out_dir: str) -> None:
    from contensou_sym import similarity

    md = ["# The sphere under the exact law (1.3)/(1.5) vs the Padé fits (1.4)/(1.6)", "",
          "u0 = 1, v0 = μ k0. τ* by the quadratures of `similarity.law_stop_time` (15 digits); "
          "u_end = u on the orbit where k = v/(μu) = 1e-3 (end of the slip phase, v ≈ 0 after it).", "",
          "| μ | k0 | τ*_Padé | τ*_exact | τ*_exact/τ*_Padé − 1 | u_end Padé | u_end exact | ratio − 1 |",
          "|---|---|---|---|---|---|---|---|"]
    for mu in mus:
        for k0 in k0s:
            v0 = mu * k0
            tp = ns.stop_time(mu, 1.0, v0)
            te = float(similarity.law_stop_time(mu, 1.0, v0, "exact", dps=15))
            up = float(similarity.law_orbit(mu, 1.0, v0, [1e-3], "pade", dps=15)[0][0]) if k0 > 1e-3 else 1.0
            ue = float(similarity.law_orbit(mu, 1.0, v0, [1e-3], "exact", dps=15)[0][0]) if k0 > 1e-3 else 1.0
            md.append(f"| {mu:g} | {k0:g} | {tp:.10g} | {te:.10g} | {te / tp - 1:+.3e} | {up:.8f} | {ue:.8f} | "
                      f"{ue / up - 1:+.2e} |")
            print(md[-1], flush=True)
    with open(os.path.join(out_dir, "sphere_law_table.md"), "w", encoding="utf-8") as fh:
        fh.write("\n".join(md) + "\n")


def _kappa(mu, u0, v0, tau, which, h=1e-6):
    """Σ |d ln value/d ln input| over (μ, u0, v0, τ), central differences of the numeric solution."""
    k = 0.0
    for i in range(4):
        a, b = [mu, u0, v0, tau], [mu, u0, v0, tau]
        a[i] *= 1 + h
        b[i] *= 1 - h
        if i == 0 and a[0] > 1:
            a[0], b[0] = mu, mu * (1 - 2 * h)
        fa, fb = ns.trajectory(*a)[which], ns.trajectory(*b)[which]
        if fa > 0 and fb > 0:
            k += abs(np.log(fa / fb) / ((a[i] - b[i]) / [mu, u0, v0, tau][i]))
    return k


def accuracy(n_stop: int, n_orbits: int, out_dir: str) -> None:
    """τ* and (u, v)(τ) against the Taylor-series reference at 30 digits; κ for each trajectory value."""
    rng = np.random.default_rng(11)
    lines = ["# numeric.sphere against reference (Taylor integration of (2.6), 30 digits)", "",
             "μ ∈ [1e-4, 1] and u0, v0 ∈ [1e-3, 1e3] log-uniform (the axes and tiny speeds: tests/test_numeric_sphere.py).", "",
             "| quantity | points | max rel. error | max error/(4κε) | max κ |", "|---|---|---|---|---|"]
    errs = []
    for _ in range(n_stop):
        mu, u0, v0 = 10 ** rng.uniform(-4, 0), 10 ** rng.uniform(-3, 3), 10 ** rng.uniform(-3, 3)
        ref = reference.stop_time(mu, u0, v0, dps=30)
        errs.append(float(abs(ns.stop_time(mu, u0, v0) - ref) / ref))
    lines.append(f"| τ* | {n_stop} | {max(errs):.2e} | | ~2 (homogeneous of degree 1) |")
    rows = {0: [], 1: []}
    for _ in range(n_orbits):
        mu, u0, v0 = 10 ** rng.uniform(-4, 0), 10 ** rng.uniform(-3, 3), 10 ** rng.uniform(-3, 3)
        T = ns.stop_time(mu, u0, v0)
        for frac in (1e-4, 0.1, 0.5, 0.9, 0.99, 0.999):
            t = float(T * frac)
            num = ns.trajectory(mu, u0, v0, t)
            ref = reference.trajectory(mu, u0, v0, t, dps=30)
            for w in (0, 1):
                if ref[w] < 1e-300:
                    continue
                e = float(abs(num[w] - ref[w]) / ref[w])
                kap = _kappa(mu, u0, v0, t, w)
                rows[w].append((e, e / max(4 * kap * 2.2e-16, 1e-13), kap))
    for w, name in ((0, "u(τ)"), (1, "v(τ)")):
        r = np.array(rows[w])
        lines.append(f"| {name} | {len(r)} | {r[:, 0].max():.2e} | {r[:, 1].max():.2f} (bound max(1e-13, 4κε)) | "
                     f"{r[:, 2].max():.3g} |")
        well = r[r[:, 2] < 113]
        if len(well):
            lines.append(f"| {name}, κ < 113 | {len(well)} | {well[:, 0].max():.2e} | | |")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "sphere_accuracy.md"), "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true")
    p.add_argument("--out", default="benchmarks/out")
    p.add_argument("--skip-law-table", action="store_true")
    p.add_argument("--accuracy-only", action="store_true", help="only the accuracy sweep against the reference")
    a = p.parse_args(argv)
    if a.accuracy_only:
        accuracy(40 if a.quick else 200, 8 if a.quick else 30, a.out)
        return 0
    mus = (0.3, 0.1, 0.01, 0.001)
    rtols = (1e-6, 1e-9, 1e-12) if a.quick else (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12)
    per_tau, ratio = exact_timing()
    print(f"exact: {per_tau * 1e6:.2f} µs per τ* on a batch of 1e4 ({ratio:.0f}× np.arcsin)")
    rows = peers(mus, rtols, a.out)
    write_peers(rows, past_the_stop(mus), per_tau, ratio, a.out)
    if not a.skip_law_table:
        law_table((0.3, 0.1, 0.01) if a.quick else (0.3, 0.1, 0.01, 0.001), (0.3, 3.0, 30.0), a.out)
    print(f"wrote {a.out}/sphere_peers.md, sphere_peers.png, sphere_law_table.md")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
