"""Error of the small-μ asymptotics against the exact slip time and trajectory.

    python benchmarks/bench_asymptotics.py            # μ from 0.3 to 1e-5, ~2-4 minutes
    python benchmarks/bench_asymptotics.py --quick    # fewer μ and k_0

Reference: the exact slip time of :mod:`contensou_sym.similarity` (Gauss ₂F₁) at 60 digits,
itself checked against the independent quadrature ``asymptotics.reference_stop_time`` in the
tests.  The asymptotic orders are evaluated in mpmath from the SymPy expressions (so errors far
below float64 are measured) and in float64 by ``numeric.stop_time_asymptotic``.

Writes benchmarks/out/asymptotics.md (tables, fitted exponents, measured error-bound constants)
and benchmarks/out/asymptotics_error.png (log-log error against μ, one line per order).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import mpmath as mp
import numpy as np
import sympy as sp

from contensou_sym import asymptotics as A
from contensou_sym import bench_baselines as bb
from contensou_sym import similarity as S
from contensou_sym.numeric import asymptotics as N
from contensou_sym.symbols import mu, q_0, q_ratio, u_0, v_0

DPS = 60
ORDERS = (0, 1, 2)


def _functions():
    exact = sp.lambdify((mu, u_0, v_0), S.stop_time(), "mpmath")
    orders = {n: sp.lambdify((mu, u_0, v_0), A.stop_time_asymptotic(n), "mpmath") for n in ORDERS}
    return exact, orders


def _fit(mus, errs, log_power: int = 0) -> float:
    """Least-squares slope of ln(err / ln^p(1/μ)) against ln μ."""
    x = np.log(np.asarray(mus, dtype=float))
    y = np.log(np.asarray(errs, dtype=float)) - log_power * np.log(np.log(1 / np.asarray(mus, dtype=float)))
    return float(np.polyfit(x, y, 1)[0])


def stop_time_table(mus, cases, exact, orders):
    """{case: {n: [relative error at each μ]}}, with the float64 error alongside."""
    out, f64 = {}, {}
    with mp.workdps(DPS):
        for name, v0_of_mu in cases.items():
            out[name] = {n: [] for n in ORDERS}
            f64[name] = {n: [] for n in ORDERS}
            for m in mus:
                M = mp.mpf(m)
                V0 = v0_of_mu(M)
                ref = exact(M, mp.mpf(1), V0)
                for n in ORDERS:
                    out[name][n].append(float(abs(orders[n](M, mp.mpf(1), V0) - ref) / ref))
                    f = N.stop_time_asymptotic(float(m), 1.0, float(V0), n)
                    f64[name][n].append(float(abs(mp.mpf(float(f)) - ref) / ref))
    return out, f64


def sup_over_k0(mus, exact, orders, k0s):
    """max over k_0 of the relative error, and the ratio to the bound's μ-shape."""
    sup = {n: [] for n in ORDERS}
    with mp.workdps(DPS):
        for m in mus:
            M = mp.mpf(m)
            for n in ORDERS:
                worst = 0.0
                for k0 in k0s:
                    V0 = M * mp.mpf(k0)
                    ref = exact(M, mp.mpf(1), V0)
                    worst = max(worst, float(abs(orders[n](M, mp.mpf(1), V0) - ref) / ref))
                sup[n].append(worst)
    return sup


def _shape(m: float, n: int) -> float:
    return m ** (2 * n + 2) * (1 + math.log1p(1 / (m * m))) ** (n + 1)


def trajectory_errors(mus, q0: float, npts: int):
    """Composite vs exact trajectory (parametric in q): max |Δu|/u_0 and max |Δv|/v_0, per order."""
    u_q, v_q = S.orbit()
    vf = sp.lambdify((mu, u_0, v_0, q_0, q_ratio), v_q, "mpmath")
    T = sp.lambdify((mu, u_0, v_0), S.stop_time(), "mpmath")
    res = {n: {"u": [], "v": [], "tau*": []} for n in (0, 1)}
    with mp.workdps(30):
        for m in mus:
            M, U0, V0 = mp.mpf(m), mp.mpf(1), mp.mpf(q0)
            Q0 = V0 / U0
            tstar = T(M, U0, V0)
            # ln(q/q_0) down to where u ≈ 1e-3 u_0 in the pivot stage (u ∝ q^(5μ²/14))
            depth = 14 * math.log(1e3) / (5 * m * m) + 20
            lq = -np.concatenate([np.geomspace(1e-4, depth, npts)])
            taus, us, vs = [], [], []
            for x in lq:
                qq = Q0 * mp.exp(x)
                vv = vf(M, U0, V0, Q0, qq)
                uu = vv / qq
                taus.append(float(tstar - T(M, uu, vv)))
                us.append(uu)
                vs.append(vv)
            for n in (0, 1):
                uc, vc = N.trajectory_asymptotic(m, 1.0, q0, np.array(taus), order=n)
                res[n]["u"].append(max(float(abs(mp.mpf(float(a)) - b)) for a, b in zip(uc, us)))
                res[n]["v"].append(max(float(abs(mp.mpf(float(a)) - b) / V0) for a, b in zip(vc, vs)))
                comp = A.composite(n)
                tc = float(comp["tau"].subs({mu: m, u_0: 1, v_0: q0, sp.Symbol("v", positive=True): 0}))
                res[n]["tau*"].append(abs(tc - float(tstar)) / float(tstar))
    return res


def speed(n_points: int, rounds: int) -> list[str]:
    """ns per value of each order and of the exact float64 τ*, with the ratios to both baselines
    (np.arcsin on n uniform values in [−1, 1], the reference loop on n values), best of ``rounds``."""
    import contensou_sym.numeric as cn

    rng = np.random.default_rng(0)
    m = 10 ** rng.uniform(-5, -0.6, n_points)
    u = 10 ** rng.uniform(-2, 2, n_points)
    v = m * u * 10 ** rng.uniform(-3, 6, n_points)
    x = rng.uniform(-1, 1, n_points)

    def best(f) -> float:
        f()
        ts = []
        for _ in range(rounds):
            t = time.perf_counter()
            f()
            ts.append(time.perf_counter() - t)
        return min(ts) / n_points * 1e9

    base = {nm: best(f) for nm, f in bb.baseline_functions(n_points, x).items()}
    rows = []
    for n in ORDERS:
        rows.append((f"stop_time_asymptotic order {n}", best(lambda n=n: N.stop_time_asymptotic(m, u, v, n))))
    rows.append(("numeric.stop_time (exact)", best(lambda: cn.stop_time(m, u, v))))
    out = bb.speed_header(base, f"{n_points} values (np.arcsin on uniform x in [-1, 1])", f"best of {rounds}")
    out += ["", f"{n_points} random points (μ ∈ [1e-5, 0.25], k_0 ∈ [1e-3, 1e6]), best of {rounds}", "",
            "| method | ns/value | × np.arcsin | × ref. loop |", "|---|---|---|---|"]
    out += [f"| {name} | {ns:.1f} | {bb.ratio_cells(ns, base, '.1f')} |" for name, ns in rows]
    return out


def chart(mus, table, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    styles = {"k0 = 1": "-", "v0/u0 = 1": "--"}
    colors = {0: "C0", 1: "C1", 2: "C2"}
    for case, style in styles.items():
        for n in ORDERS:
            ax.loglog(mus, table[case][n], style, color=colors[n], marker="o", ms=3,
                      label=f"order {n}, {case}")
    ax.set_xlabel("μ = ε/R")
    ax.set_ylabel("relative error of τ*")
    ax.set_title("Small-μ slip time: error of each order (exact: ₂F₁ at 60 digits)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--out", default="benchmarks/out")
    args = p.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    mus = [0.3, 0.1, 0.03, 0.01, 3e-3, 1e-3, 1e-4, 1e-5] if not args.quick else [0.3, 0.1, 0.01, 1e-3, 1e-5]
    exact, orders = _functions()
    cases = {"k0 = 0.1": lambda M: M / 10, "k0 = 1": lambda M: M, "k0 = 10": lambda M: 10 * M,
             "v0/u0 = 1": lambda M: mp.mpf(1), "v0/u0 = 100": lambda M: mp.mpf(100)}
    table, f64 = stop_time_table(mus, cases, exact, orders)
    k0s = [0.0] + list(np.geomspace(1e-3, 1e12, 31 if args.quick else 61))
    sup = sup_over_k0(mus[:-1] if not args.quick else mus, exact, orders, k0s)
    sup_mus = mus[:-1] if not args.quick else mus
    traj = trajectory_errors([0.3, 0.1, 0.03, 0.01, 1e-3] if not args.quick else [0.1, 0.01], 1.0,
                             60 if not args.quick else 25)
    lines = ["# Small-μ asymptotics: measured errors", "",
             f"Command: `python benchmarks/bench_asymptotics.py{' --quick' if args.quick else ''}`  "
             f"({time.perf_counter() - t0:.0f} s). Reference: exact τ* (similarity, ₂F₁) at {DPS} digits.",
             "", "## Relative error of τ*_n (mpmath evaluation of the expansion)", ""]
    head = "| case | order | " + " | ".join(f"μ={m:g}" for m in mus) + " | fitted exponent (μ ≤ 0.01) | predicted |"
    lines += [head, "|" + "---|" * (len(mus) + 4)]
    fits = {}
    for case in cases:
        fixed_ratio = case.startswith("v0/u0")
        for n in ORDERS:
            errs = table[case][n]
            sel = [(m, e) for m, e in zip(mus, errs) if m <= 0.01]
            pw = (n + 1) if fixed_ratio else 0
            slope = _fit([m for m, _ in sel], [e for _, e in sel])
            slope_log = _fit([m for m, _ in sel], [e for _, e in sel], pw)
            fits[(case, n)] = (slope, slope_log)
            pred = f"{2 * n + 2}" + (f" with ln^{n + 1}(1/μ) (fit after dividing: {slope_log:.3f})" if fixed_ratio else "")
            lines.append(f"| {case} | {n} | " + " | ".join(f"{e:.3e}" for e in errs) + f" | {slope:.3f} | {pred} |")
    lines += ["", "## float64 (`numeric.stop_time_asymptotic`) relative error, same cases", "",
              head.replace(" fitted exponent (μ ≤ 0.01) | predicted |", ""), "|" + "---|" * (len(mus) + 2)]
    for case in cases:
        for n in ORDERS:
            lines.append(f"| {case} | {n} | " + " | ".join(f"{e:.2e}" for e in f64[case][n]) + " |")
    lines += ["", "## Worst case over k_0 ∈ {0} ∪ [1e-3, 1e12] and the error-bound constants", "",
              "ratio = sup_k0(rel. error) / (μ^(2n+2) (1 + ln(1 + 1/μ²))^(n+1))", "",
              "| order | " + " | ".join(f"μ={m:g}" for m in sup_mus) + " | max ratio | C_n = 1.25 × max |",
              "|" + "---|" * (len(sup_mus) + 3)]
    consts = {}
    for n in ORDERS:
        ratios = [s / _shape(m, n) for m, s in zip(sup_mus, sup[n])]
        consts[n] = 1.25 * max(ratios)
        lines.append(f"| {n} | " + " | ".join(f"{s:.2e} ({r:.3f})" for s, r in zip(sup[n], ratios))
                     + f" | {max(ratios):.4f} | {consts[n]:.4g} |")
    lines += ["", f"Stored in `numeric/asymptotics.py`: ERROR_BOUND = {N.ERROR_BOUND}; measured here: "
              + "{" + ", ".join(f"{n}: {consts[n]:.4g}" for n in ORDERS) + "}", "",
              "## Composite trajectory (float64 `numeric.trajectory_asymptotic`) vs exact, v0/u0 = 1", "",
              "| order | quantity | " + " | ".join(f"μ={m:g}" for m in ([0.3, 0.1, 0.03, 0.01, 1e-3] if not args.quick else [0.1, 0.01])) + " |",
              "|---|---|" + "---|" * (5 if not args.quick else 2)]
    for n in (0, 1):
        for qn, label in (("u", "max |u_c − u|/u0 at the exact τ"), ("v", "max |v_c − v|/v0"),
                          ("tau*", "|τ*_c − τ*|/τ*")):
            lines.append(f"| {n} | {label} | " + " | ".join(f"{e:.2e}" for e in traj[n][qn]) + " |")
    lines += ["", "## Speed (float64)", ""] + speed(20000 if args.quick else 200000, 3 if args.quick else 7)
    (out / "asymptotics.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    chart(mus, table, out / "asymptotics_error.png")
    print("\n".join(lines))
    print(f"\nwrote {out / 'asymptotics.md'} and {out / 'asymptotics_error.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
