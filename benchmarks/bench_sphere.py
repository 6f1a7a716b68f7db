"""Benchmark: the Padé-law slip time of the sphere in closed form vs SciPy's ODE solvers on (2.6).

Run on demand (never in the unit tests):

    .venv/bin/python benchmarks/bench_sphere.py [--quick] [--out benchmarks/figures]
    .venv/bin/python benchmarks/bench_sphere.py --accuracy-only [--quick] [--out benchmarks/figures]

Every call names its law: ``numeric.stop_time``/``trajectory`` default to the exact law (1.3)/(1.5)
now, and this script benchmarks the closed form under the Padé fits (1.4)/(1.6), ``law="pade"``,
against SciPy and against ``reference.stop_time``/``trajectory`` with ``law="pade"``.  The
float64 exact-law path (``law="exact"``, the similarity quadrature) gets extra rows where that is
cheap; its own benchmark against the other slip models is ``bench_slip_models.py``.

1. Peers.  scipy.integrate.solve_ivp with RK45, DOP853, Radau, BDF, LSODA at rtol 1e-6 … 1e-12
   (atol = rtol · 1e-6, the speeds being O(1)) on (2.6) under the Padé law from u0 = v0 = 1,
   μ ∈ {0.3, 0.1, 0.01, 0.001}, with a terminal event at u = 0 (the end of slip: u → 0 linearly
   while v is already ~0); a solver that never crosses u = 0 stalls at the stop (the right-hand
   side jumps there), and its last time is taken as its τ* ("stall").  Error in τ* against
   ``numeric.stop_time(law="pade")`` (itself within 1e-15 of the mpmath reference, checked here),
   right-hand-side evaluations, wall time.  Solvers are capped at 300 000 evaluations ("cap").
   A second run without the event shows what happens past τ* (the right-hand side is 0/0 at u = v = 0).
   Extra row per μ: the exact-law float64 quadrature against ``reference.stop_time(law="exact")``.
2. The exact law (1.3)/(1.5) against the Padé fits: τ*_exact/τ*_Padé − 1 over μ and k0 = v0/(μu0),
   and u at the end of the slip phase (k = 1e-3 on the orbit): float64, ``numeric.stop_time`` under
   both laws, the Padé orbit ``numeric.sphere.orbit`` and the exact-law orbit u0 exp(−∫α dln k) by
   scipy quad; ``--law-table-mpmath`` adds the mpmath quadrature ``similarity.law_stop_time``
   (minutes per point).
3. ``--accuracy-only``: τ* and (u, v)(τ) of the Padé closed form against the reference (Taylor
   integration, 30 digits), plus a few points of the exact-law path against ``reference`` (law="exact").

Speeds are ratios to baselines timed in the same run (the two of ``contensou_sym.bench_baselines``,
np.arcsin and the reference loop, on arrays of the batch's size; the Padé closed form for the
exact-law path and the SciPy rows), by the interleaved rounds of
:func:`contensou_sym.bench.interleaved_times`.

Writes ``sphere_peers.md``, ``sphere_peers.png`` (cost against error), ``sphere_law_table.md`` and
(``--accuracy-only``) ``sphere_accuracy.md``.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

from contensou_sym import bench_baselines as bb
from contensou_sym import reference
from contensou_sym.bench import interleaved_times
from contensou_sym.numeric import sphere as ns

PADE = "pade"
_REF_NO_LAW: list[str] = []   # set if reference.* does not take ``law`` (then it is the Padé law)


def ref_stop_time(mu, u0, v0, law=PADE, dps=30):
    """``reference.stop_time`` under ``law``; a reference without the ``law`` argument is the Padé law."""
    try:
        return reference.stop_time(mu, u0, v0, law=law, dps=dps)
    except TypeError:
        if law != PADE:
            raise
        _REF_NO_LAW.append("stop_time")
        return reference.stop_time(mu, u0, v0, dps=dps)


def ref_trajectory(mu, u0, v0, tau, law=PADE, dps=30):
    try:
        return reference.trajectory(mu, u0, v0, tau, law=law, dps=dps)
    except TypeError:
        if law != PADE:
            raise
        _REF_NO_LAW.append("trajectory")
        return reference.trajectory(mu, u0, v0, tau, dps=dps)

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
    T = ns.stop_time(mu, 1.0, 1.0, law=PADE)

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


def exact_timing(n: int = 10_000, rounds: int = 5) -> dict:
    """Per τ* on a batch of n random (μ, u0, v0): the Padé closed form (its ratios to both baselines
    on n values) and the exact-law quadrature (its ratio to the Padé closed form); fastest of
    interleaved rounds."""
    rng = np.random.default_rng(0)
    mu = 10 ** rng.uniform(-4, 0, n)
    u0, v0 = 10 ** rng.uniform(-3, 3, n), 10 ** rng.uniform(-3, 3, n)
    x = rng.uniform(0, 1, n)
    t = interleaved_times({**bb.baseline_functions(n, x), "pade": lambda: ns.stop_time(mu, u0, v0, law=PADE),
                           "exact": lambda: ns.stop_time(mu, u0, v0, law="exact")}, rounds,
                          reps={b: max(1, 200_000 // n) for b in bb.BASELINES})   # baselines warm, ~1 ms a round
    best = {k: min(v) for k, v in t.items()}
    return dict(pade=best["pade"] / n, pade_arcsin=best["pade"] / best["np.arcsin"], exact=best["exact"] / n,
                exact_pade=best["exact"] / best["pade"], n=n, rounds=rounds,
                base_ns={b: best[b] / n * 1e9 for b in bb.BASELINES if b in best})


CLOSED = "closed form (numeric.stop_time, law='pade')"
EXACT_LAW = "exact law, float64 quadrature (law='exact')"


def _is_ours(method: str) -> bool:
    return method in (CLOSED, EXACT_LAW)


def peers(mus, rtols, out_dir: str) -> list[dict]:
    rows = []
    for mu in mus:
        T = ns.stop_time(mu, 1.0, 1.0, law=PADE)
        ref = ref_stop_time(mu, 1.0, 1.0, law=PADE, dps=30)
        exact_err = float(abs(T - ref) / ref)
        one = interleaved_times({"pade": lambda: ns.stop_time(mu, 1.0, 1.0, law=PADE),
                                 "exact": lambda: ns.stop_time(mu, 1.0, 1.0, law="exact")}, 5, reps=200)
        rows.append(dict(mu=mu, method=CLOSED, rtol=np.nan, status="closed form", nfev=0,
                         wall=min(one["pade"]), err=exact_err))
        try:   # the exact-law path against its own reference (a different law: not comparable with the rows below)
            ref_e = ref_stop_time(mu, 1.0, 1.0, law="exact", dps=20)
            err_e = float(abs(ns.stop_time(mu, 1.0, 1.0, law="exact") - ref_e) / ref_e)
        except (TypeError, ValueError) as exc:
            print(f"reference.stop_time(law='exact') unavailable: {exc}", file=sys.stderr)
            err_e = np.nan
        rows.append(dict(mu=mu, method=EXACT_LAW, rtol=np.nan, status="quadrature, vs reference(law='exact')",
                         nfev=0, wall=min(one["exact"]), err=err_e))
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
        T = ns.stop_time(mu, 1.0, 1.0, law=PADE)
        for method in ("RK45", "LSODA"):
            r = solve(method, mu, 1e-8, event=False, t_end=1.5 * T)
            if r["status"] == "cap":
                lines.append(f"| {mu:g} | {method} | capped at {CAP} evaluations | | | | |")
                continue
            lines.append(f"| {mu:g} | {method} | {r['status']} | {r['vmin']:.3g} | {r['umin']:.3g} | {r['nan']} | "
                         f"{r['t_last']:.3f} |")
    return lines


def write_peers(rows, lines_past, tm, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    md = ["# Slip time of the sphere under the Padé law: closed-form solution vs SciPy solve_ivp on (2.6)", ""]
    md += bb.speed_header(tm["base_ns"], f"{tm['n']} values (np.arcsin on uniform x in [0, 1])",
                          f"fastest of {tm['rounds']} interleaved rounds with the batch below "
                          f"({max(1, 200_000 // tm['n'])} calls a round)", per="τ*") + [""]
    md += [f"u0 = v0 = 1, the Padé fits (1.4)/(1.6).  Closed form: `numeric.stop_time(law=\"pade\")`, batch of "
          f"{tm['n']} random (μ, u0, v0): {tm['pade'] * 1e6:.2f} µs per τ* "
          "({:.0f}× np.arcsin, {:.0f}× the reference loop, same run).  ".format(*bb.ratios(tm["pade"] * 1e9, tm["base_ns"]))
          + "The exact law (1.3)/(1.5) by the float64 quadrature "
          f"(`law=\"exact\"`) on the same batch: {tm['exact'] * 1e6:.2f} µs per τ*, {tm['exact_pade']:.2f}× the Padé "
          "closed form.  Single-call times below include the Python overhead; the exact-law rows solve a different "
          "law (error against `reference.stop_time(law=\"exact\", dps=20)`) and are not in the SciPy comparison."
          + (f"  (`reference.{'/'.join(sorted(set(_REF_NO_LAW)))}` took no `law` argument: called without, the Padé law.)"
             if _REF_NO_LAW else ""), "",
          "| μ | method | rtol | status | RHS evals | wall [ms] | wall / closed form per τ* in the batch "
          "| × np.arcsin | × ref. loop | rel. error of τ* |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        rt = "" if np.isnan(r["rtol"]) else f"{r['rtol']:.0e}"
        md.append(f"| {r['mu']:g} | {r['method']} | {rt} | {r['status']} | {r['nfev']} | {r['wall'] * 1e3:.3f} | "
                  f"{r['wall'] / tm['pade']:.3g} | {bb.ratio_cells(r['wall'] * 1e9, tm['base_ns'])} | {r['err']:.2e} |")
    md += ["", "## Without the terminal event, to 1.5 τ* (rtol 1e-8)", ""] + lines_past
    best = {}
    for r in rows:
        if _is_ours(r["method"]) or not np.isfinite(r["err"]):
            continue
        key = r["mu"]
        if key not in best or (r["err"], r["wall"]) < (best[key]["err"], best[key]["wall"]):
            best[key] = r
    md += ["", "## Best SciPy result per μ (smallest error)", "",
           "| μ | method | rtol | error | wall [ms] | closed-form error | closed-form wall [ms] | SciPy wall / closed form |",
           "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["method"] == CLOSED and r["mu"] in best:
            b = best[r["mu"]]
            md.append(f"| {r['mu']:g} | {b['method']} | {b['rtol']:.0e} | {b['err']:.2e} | {b['wall'] * 1e3:.2f} | "
                      f"{r['err']:.2e} | {r['wall'] * 1e3:.4f} | {b['wall'] / r['wall']:.3g} |")
    with open(os.path.join(out_dir, "sphere_peers.md"), "w", encoding="utf-8") as fh:
        fh.write("\n".join(md) + "\n")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    mus = sorted({r["mu"] for r in rows}, reverse=True)
    fig, axes = plt.subplots(1, len(mus), figsize=(4.2 * len(mus), 4.8), layout="constrained", sharey=True)
    for ax, mu in zip(np.atleast_1d(axes), mus):
        for j, method in enumerate(METHODS):
            pts = [(r["wall"] / tm["pade"], r["err"]) for r in rows if r["mu"] == mu and r["method"] == method
                   and np.isfinite(r["err"])]
            w, e = zip(*pts) if pts else ((), ())
            ax.loglog(w, np.maximum(e, 1e-17), "o-", color=f"C{j}", ms=4,
                      label=method if pts else f"{method} (no τ*: capped or missed)")
        ex = [r for r in rows if r["mu"] == mu and r["method"] == CLOSED][0]
        ax.loglog([1.0], [max(ex["err"], 1e-17)], "k*", ms=12, label=f"Padé closed form, per τ* in a {tm['n']} batch (= 1)")
        ax.loglog([ex["wall"] / tm["pade"]], [max(ex["err"], 1e-17)], "k^", ms=8, label="Padé closed form, one call")
        ee = [r for r in rows if r["mu"] == mu and r["method"] == EXACT_LAW][0]
        if np.isfinite(ee["err"]):
            ax.loglog([ee["wall"] / tm["pade"]], [max(ee["err"], 1e-17)], "D", color="0.5", ms=6,
                      label="exact-law quadrature, one call (vs its own reference)")
        ax.set_title(f"μ = {mu:g}")
        ax.set_xlabel("time per τ* / closed form per τ* in the batch")
    np.atleast_1d(axes)[0].set_ylabel("relative error of τ* (0 plotted at 1e-17)")
    handles, labels = np.atleast_1d(axes)[0].get_legend_handles_labels()
    for ax in np.atleast_1d(axes)[1:]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    fig.legend(handles, labels, loc="outside lower center", ncol=5, fontsize=8, frameon=False)
    fig.suptitle("Slip time τ* under the Padé law (2.6): SciPy solve_ivp vs the closed form, u0 = v0 = 1 "
                 f"(closed form: {tm['pade'] * 1e6:.1f} µs per τ* in the batch, this run)")
    fig.savefig(os.path.join(out_dir, "sphere_peers.png"), dpi=120)
    plt.close(fig)


def _u_exact_orbit(mu: float, u0: float, v0: float, k: float) -> float:
    """u where k = v/(μu) on the exact-law orbit: the scipy quad of ``bench_slip_models`` (float64)."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from bench_slip_models import u_on_exact_orbit

    return u_on_exact_orbit(mu, u0, v0 / (mu * u0), k)


def law_table(mus, k0s, out_dir: str, mpmath: bool = False) -> None:
    md = ["# The sphere under the exact law (1.3)/(1.5) vs the Padé fits (1.4)/(1.6)", "",
          "u0 = 1, v0 = μ k0.  τ*: `numeric.stop_time` with `law=\"pade\"` (closed form) and `law=\"exact\"` "
          "(float64 similarity quadrature, within ~1e-14 of the mpmath reference)"
          + ("; last column: the mpmath quadrature `similarity.law_stop_time` (15 digits) against the float64 one"
             if mpmath else "") + ".  u_end = u on the orbit where k = v/(μu) = 1e-3 (end of the slip phase, "
          "v ≈ 0 after it): Padé `numeric.sphere.orbit`, exact law u0 exp(−∫ α dln k) by scipy quad "
          "(α = 5μ²kM/(7F − 5μ²kM), `numeric.friction`).", "",
          "| μ | k0 | τ*_Padé | τ*_exact | τ*_exact/τ*_Padé − 1 | u_end Padé | u_end exact | ratio − 1 |"
          + (" τ*_exact mpmath/float64 − 1 |" if mpmath else ""),
          "|---|---|---|---|---|---|---|---|" + ("---|" if mpmath else "")]
    for mu in mus:
        for k0 in k0s:
            v0 = mu * k0
            tp = float(ns.stop_time(mu, 1.0, v0, law=PADE))
            te = float(ns.stop_time(mu, 1.0, v0, law="exact"))
            up = float(ns.orbit(mu, 1.0, v0, mu * 1e-3)[0]) if k0 > 1e-3 else 1.0
            ue = _u_exact_orbit(mu, 1.0, v0, 1e-3) if k0 > 1e-3 else 1.0
            row = (f"| {mu:g} | {k0:g} | {tp:.10g} | {te:.10g} | {te / tp - 1:+.3e} | {up:.8f} | {ue:.8f} | "
                   f"{ue / up - 1:+.2e} |")
            if mpmath:
                from contensou_sym import similarity

                tm = float(similarity.law_stop_time(mu, 1.0, v0, "exact", dps=15))
                row += f" {tm / te - 1:+.1e} |"
            md.append(row)
            print(md[-1], flush=True)
    with open(os.path.join(out_dir, "sphere_law_table.md"), "w", encoding="utf-8") as fh:
        fh.write("\n".join(md) + "\n")


def _kappa(mu, u0, v0, tau, which, h=1e-6, law=PADE):
    """Σ |d ln value/d ln input| over (μ, u0, v0, τ), central differences of the numeric solution."""
    k = 0.0
    for i in range(4):
        a, b = [mu, u0, v0, tau], [mu, u0, v0, tau]
        a[i] *= 1 + h
        b[i] *= 1 - h
        if i == 0 and a[0] > 1:
            a[0], b[0] = mu, mu * (1 - 2 * h)
        fa, fb = ns.trajectory(*a, law=law)[which], ns.trajectory(*b, law=law)[which]
        if fa > 0 and fb > 0:
            k += abs(np.log(fa / fb) / ((a[i] - b[i]) / [mu, u0, v0, tau][i]))
    return k


def accuracy(n_stop: int, n_orbits: int, out_dir: str, n_exact: int = 0, n_exact_orbits: int = 0) -> None:
    """τ* and (u, v)(τ) of the Padé closed form against the Taylor-series reference at 30 digits
    (κ for each trajectory value); then the exact-law path against ``reference`` (law="exact")."""
    rng = np.random.default_rng(11)
    lines = ["# numeric.sphere against reference", "",
             "Padé law (`law=\"pade\"`, closed form) against `reference.stop_time`/`trajectory(law=\"pade\")` "
             "(Taylor integration of (2.6), 30 digits); μ ∈ [1e-4, 1] and u0, v0 ∈ [1e-3, 1e3] log-uniform "
             "(the axes and tiny speeds: tests/test_numeric_sphere.py).", "",
             "| quantity | points | max rel. error | max error/(4κε) | max κ |", "|---|---|---|---|---|"]
    errs = []
    for _ in range(n_stop):
        mu, u0, v0 = 10 ** rng.uniform(-4, 0), 10 ** rng.uniform(-3, 3), 10 ** rng.uniform(-3, 3)
        ref = ref_stop_time(mu, u0, v0, law=PADE, dps=30)
        errs.append(float(abs(ns.stop_time(mu, u0, v0, law=PADE) - ref) / ref))
    lines.append(f"| τ* | {n_stop} | {max(errs):.2e} | | ~2 (homogeneous of degree 1) |")
    rows = {0: [], 1: []}
    for _ in range(n_orbits):
        mu, u0, v0 = 10 ** rng.uniform(-4, 0), 10 ** rng.uniform(-3, 3), 10 ** rng.uniform(-3, 3)
        T = ns.stop_time(mu, u0, v0, law=PADE)
        for frac in (1e-4, 0.1, 0.5, 0.9, 0.99, 0.999):
            t = float(T * frac)
            num = ns.trajectory(mu, u0, v0, t, law=PADE)
            ref = ref_trajectory(mu, u0, v0, t, law=PADE, dps=30)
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
    if n_exact or n_exact_orbits:
        lines += _accuracy_exact(n_exact, n_exact_orbits, rng)
    if _REF_NO_LAW:
        lines.append(f"\n(`reference.{'/'.join(sorted(set(_REF_NO_LAW)))}` took no `law` argument: called without, "
                     "which is the Padé law.)")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "sphere_accuracy.md"), "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def _accuracy_exact(n_stop: int, n_orbits: int, rng) -> list[str]:
    """The float64 exact-law path (``law="exact"``) against ``reference`` (law="exact", 20 digits)."""
    lines = ["", "Exact law (`law=\"exact\"`, float64 similarity quadrature) against "
             "`reference.stop_time`/`trajectory(law=\"exact\", dps=20)` (a few points: seconds each):", "",
             "| quantity | points | max rel. error | max error/(4κε) | max κ |", "|---|---|---|---|---|"]
    try:
        errs = []
        for _ in range(n_stop):
            mu, u0, v0 = 10 ** rng.uniform(-4, 0), 10 ** rng.uniform(-3, 3), 10 ** rng.uniform(-3, 3)
            ref = ref_stop_time(mu, u0, v0, law="exact", dps=20)
            errs.append(float(abs(ns.stop_time(mu, u0, v0, law="exact") - ref) / ref))
        rows = {0: [], 1: []}
        for _ in range(n_orbits):
            mu, u0, v0 = 10 ** rng.uniform(-4, 0), 10 ** rng.uniform(-3, 3), 10 ** rng.uniform(-3, 3)
            T = ns.stop_time(mu, u0, v0, law="exact")
            for frac in (0.1, 0.5, 0.9, 0.999):
                t = float(T * frac)
                num = ns.trajectory(mu, u0, v0, t, law="exact")
                ref = ref_trajectory(mu, u0, v0, t, law="exact", dps=20)
                for w in (0, 1):
                    if ref[w] < 1e-300:   # underflows in float64 (v ~ (τ* − τ)^(14/(5μ²)))
                        continue
                    e = float(abs(num[w] - ref[w]) / ref[w])
                    kap = _kappa(mu, u0, v0, t, w, law="exact")
                    rows[w].append((e, e / max(4 * kap * 2.2e-16, 1e-13), kap))
    except (TypeError, ValueError, ArithmeticError) as exc:
        return lines[:1] + [f"(reference with law=\"exact\" unavailable: {type(exc).__name__}: {exc})"]
    if errs:
        lines.append(f"| τ* | {len(errs)} | {max(errs):.2e} | | ~2 |")
    for w, name in ((0, "u(τ)"), (1, "v(τ)")):
        if rows[w]:
            r = np.array(rows[w])
            lines.append(f"| {name} | {len(r)} | {r[:, 0].max():.2e} | {r[:, 1].max():.2f} (bound max(1e-13, 4κε)) | "
                         f"{r[:, 2].max():.3g} |")
    return lines


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true")
    p.add_argument("--out", default="benchmarks/out")
    p.add_argument("--skip-law-table", action="store_true")
    p.add_argument("--law-table-mpmath", action="store_true",
                   help="also the mpmath quadrature similarity.law_stop_time in the law table (minutes per point)")
    p.add_argument("--accuracy-only", action="store_true", help="only the accuracy sweep against the reference")
    a = p.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    if a.accuracy_only:
        accuracy(40 if a.quick else 200, 8 if a.quick else 30, a.out, n_exact=3 if a.quick else 10,
                 n_exact_orbits=1 if a.quick else 4)
        return 0
    mus = (0.3, 0.1, 0.01, 0.001)
    rtols = (1e-6, 1e-9, 1e-12) if a.quick else (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12)
    tm = exact_timing(rounds=3 if a.quick else 7)
    print(bb.machine_sentence())
    print(f"Padé closed form: {tm['pade'] * 1e6:.2f} µs per τ* on a batch of {tm['n']} "
          "({:.0f}× np.arcsin, {:.0f}× the reference loop); ".format(*bb.ratios(tm["pade"] * 1e9, tm["base_ns"]))
          + f"exact-law quadrature {tm['exact'] * 1e6:.2f} µs ({tm['exact_pade']:.2f}× Padé)")
    rows = peers(mus, rtols, a.out)
    write_peers(rows, past_the_stop(mus), tm, a.out)
    if not a.skip_law_table:
        law_table((0.3, 0.1, 0.01) if a.quick else (0.3, 0.1, 0.01, 0.001), (0.3, 3.0, 30.0), a.out,
                  mpmath=a.law_table_mpmath)
    print(f"wrote {a.out}/sphere_peers.md, sphere_peers.png, sphere_law_table.md")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
