"""Slip-phase models of the sphere: error against cost, the Padé law's bias, which model wins.

    .venv/bin/python benchmarks/bench_slip_models.py [--quick] [--out benchmarks/figures]

Yardstick: the float64 exact-law similarity quadrature, ``numeric.stop_time(..., law="exact")``
(within ~1e-14 of the mpmath reference; a few points are re-checked against
``reference.stop_time(..., law="exact")`` when that is available).  Every speed is a ratio to a
baseline timed in the same run on the same batch: the Padé closed form
``numeric.stop_time(..., law="pade")``, and the two baselines of ``contensou_sym.bench_baselines``
(``np.arcsin`` on an array of the same size, the reference loop on as many values), with the
interleaved-rounds timer of :func:`contensou_sym.bench.interleaved_times` (fastest rounds, and the
median of the per-round ratios).

a. ``slip_models_cost_error.png``: every candidate of ``numeric.slip_models.candidates()`` and
   scipy ``solve_ivp`` (RK45, DOP853, Radau, BDF, LSODA at several rtol) on the exact-law
   equations (2.6), max relative error of τ* over a batch of (μ, u0, v0) (μ log-uniform in
   [1e-4, mu_max], u0, v0 log-uniform in [1e-3, 1e3]) against cost per τ* / Padé closed form,
   for mu_max = 0.05 and 1.  The ODE runs are on a subset of the batch in two formulations:
   (u, ln v) with an event at k = v/(μu) = 1e-8 and the remaining pure-pivot time added (works),
   and the raw (u, v) with an event at u = 0 (stiff and discontinuous at the end: fails often).
   Also a dense (μ, k0) sweep checking every measured error against its measured bound.
b. ``pade_bias.png``: τ*_Padé/τ*_exact − 1 over (μ, k0 = v0/(μu0)), and u along the orbit under
   both laws at equal v/u.
c. ``slip_models_region.png``: the model ``slip_model(tol, mu_max)`` returns, over (mu_max, tol).
d. Speed of the float64 exact-law path (stop_time, trajectory; exact law and ``law(1e-3)``)
   per value on a 1e4 batch / the Padé closed form on the same batch.

All tables go to ``slip_models.md``.  Progress on stderr.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path
from typing import Callable

import numpy as np

import contensou_sym.numeric as cn
from contensou_sym import bench_baselines as bb
from contensou_sym.bench import interleaved_times
from contensou_sym.numeric import _slip_model_generated as gen
from contensou_sym.numeric import _slip_model_measured as measured
from contensou_sym.numeric import slip_models as sm
from contensou_sym.numeric import sphere as nsphere

METHODS = ("RK45", "DOP853", "Radau", "BDF", "LSODA")
PANELS = (0.05, 1.0)
M0 = 3 * math.pi / 16          # M(0) of the exact law (and of (1.6))
C_PIVOT = 5 / (3 * math.pi)    # du/dτ = −C_PIVOT μ M(k)
C_SLIP = 7 / (3 * math.pi)     # dv/dτ = −C_SLIP F(k)
K_END = 1e-8                   # (u, ln v) form: end of the integration, then pure pivoting


_T0 = time.perf_counter()


def log(msg: str) -> None:
    print(f"[{time.perf_counter() - _T0:6.1f} s] {msg}", file=sys.stderr, flush=True)


def short(key: str) -> str:
    """A short label for a candidate key."""
    if key.startswith("quadrature:"):
        return "quad. minimax " + key.split(":")[-1]
    return {"order0": "small-μ order 0", "order1": "small-μ order 1", "pade": "Padé closed form",
            "exact": "quad. exact law"}.get(key, key)


def batch(n: int, mu_max: float, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return (10 ** rng.uniform(-4, math.log10(mu_max), n), 10 ** rng.uniform(-3, 3, n),
            10 ** rng.uniform(-3, 3, n))


def bound_index(mu) -> np.ndarray:
    """j with the measured bound of index j for this μ (first grid μ ≥ μ, as slip_model)."""
    return np.searchsorted(np.array(gen.MU_GRID), np.maximum(mu, gen.MU_GRID[0]) * (1 - 1e-12))


def bound(key: str, mu_max: float) -> float:
    return sm.bound(key, "stop_time", int(bound_index(mu_max)))


# ------------------------------------------------------------------ timing ---------------------

def ratio_times(fns: dict[str, Callable[[], object]], base: str, rounds: int,
                min_call: float = 0.01) -> dict[str, dict[str, float]]:
    """Seconds per call of each function and its ratio to ``base``, by interleaved rounds.

    A function faster than ``min_call`` seconds is repeated inside one timed call (so that the
    timer resolution does not matter); the result is per single call.  ``base`` is timed twice a
    round, first and last, and its time in a round is the smaller of the two (``"_noise"``: the
    ratio of the two positions' fastest rounds, a measure of the noise).  Ratios: of the fastest
    rounds (``ratio``) and the median of the per-round ratios (``ratio_median``).
    """
    again = base + " (again)"
    fns = {base: fns[base], **{k: f for k, f in fns.items() if k != base}, again: fns[base]}
    reps = {}
    for nm, f in fns.items():
        f()
        t0 = time.perf_counter()
        f()
        reps[nm] = max(1, math.ceil(min_call / max(time.perf_counter() - t0, 1e-7)))
    def repeated(f, r):
        def run():
            for _ in range(r):   # results dropped at once: r live outputs would be fresh memory each call
                f()
        return run

    wrapped = {nm: repeated(f, reps[nm]) for nm, f in fns.items()}
    t = {nm: np.array(v) / reps[nm] for nm, v in interleaved_times(wrapped, rounds).items()}
    noise = float(max(t[base].min(), t[again].min()) / min(t[base].min(), t[again].min()))
    t[base] = np.minimum(t[base], t.pop(again))
    out = {nm: {"s": float(v.min()), "ratio": float(v.min() / t[base].min()),
                "ratio_median": float(np.median(v / t[base]))} for nm, v in t.items()}
    out["_noise"] = {"s": noise, "ratio": noise, "ratio_median": noise}
    return out


# ------------------------------------------------------------------ scipy on (2.6) -------------

class _Capped(Exception):
    pass


F1 = float(cn.friction(1e-200)[0]) / 1e-200     # F'(0) of the exact law (= 3π/8)


def _rhs_lnv(mu: float, cap: int):
    """(u, ln v)' of (2.6) under the exact law (u, v > 0): u' = −(5μ/3π)M, (ln v)' = −(7/3π)F/v."""
    count = [0]

    def rhs(t, y):
        count[0] += 1
        if count[0] > cap:
            raise _Capped
        u, lv = y
        if u <= 0:
            return [0.0, 0.0]
        lk = lv - math.log(mu * u)
        if lk < -400:   # F/v = (F/k)/(μu) → F'(0)/(μu)
            return [-C_PIVOT * mu * M0, -C_SLIP * F1 / (mu * u)]
        lk = min(lk, 690.0)
        k = math.exp(lk)
        F, M = cn.friction(k)
        return [-C_PIVOT * mu * float(M), -C_SLIP * float(F) / k * math.exp(lk - lv)]

    def end(t, y):
        return y[1] - math.log(mu * max(y[0], 1e-300)) - math.log(K_END)

    end.terminal, end.direction = True, -1
    return rhs, end, count


def _rhs_raw(mu: float, cap: int):
    """(u, v)' of (2.6) under the exact law, with the signs of u and v (friction opposes)."""
    count = [0]

    def rhs(t, y):
        count[0] += 1
        if count[0] > cap:
            raise _Capped
        u, v = y
        au, av = abs(u), abs(v)
        k = av / (mu * au) if au > 0 and av < 1e300 * mu * au else math.inf
        F, M = cn.friction(k)
        return [-C_PIVOT * mu * float(M) * math.copysign(1.0, u), -C_SLIP * float(F) * math.copysign(1.0, v)]

    def end(t, y):
        return y[0]

    end.terminal, end.direction = True, -1
    return rhs, end, count


def _tail(mu: float, u: float, lv: float) -> float:
    """The time left from (u, v = e^lv) with v/(μu) ≪ 1: u/(−du/dτ), exact to O(k²)."""
    k = math.exp(min(lv - math.log(mu * u), 0.0)) if u > 0 else 0.0
    return u / (C_PIVOT * mu * float(cn.friction(k)[1])) if u > 0 else 0.0


def ode_stop_time(method: str, mu: float, u0: float, v0: float, rtol: float, form: str, cap: int) -> dict:
    """τ* by scipy solve_ivp; ``form`` "lnv" or "raw".  Integrates the similarity-scaled
    (u0, v0)/λ, λ = max(u0, v0) (exact: (u, v, τ) → λ(u, v, τ)), and scales τ* back."""
    from scipy.integrate import solve_ivp

    lam = max(u0, v0)
    us, vs = u0 / lam, v0 / lam
    t_end = 2 * (16 * us / (5 * mu) + 3 * math.pi * vs / 7)   # > τ* (the axis bound is an upper bound ×2)
    if form == "lnv":
        rhs, end, count = _rhs_lnv(mu, cap)
        y0, atol = [us, math.log(vs)], [rtol * 1e-6 * us, rtol]
    else:
        rhs, end, count = _rhs_raw(mu, cap)
        y0, atol = [us, vs], rtol * 1e-6
    t0 = time.perf_counter()
    try:
        with np.errstate(all="ignore"):
            sol = solve_ivp(rhs, (0.0, t_end), y0, method=method, rtol=rtol, atol=atol, events=end)
    except _Capped:
        return dict(status="cap", nfev=count[0], wall=time.perf_counter() - t0, tau=math.nan)
    except ValueError:   # the event's root finder: the dense output does not bracket the event
        return dict(status="event root failed", nfev=count[0], wall=time.perf_counter() - t0, tau=math.nan)
    wall = time.perf_counter() - t0
    if sol.t_events[0].size:
        te, ye = sol.t_events[0][0], sol.y_events[0][0]
        tau = te + (_tail(mu, ye[0], ye[1]) if form == "lnv" else 0.0)
        return dict(status="event", nfev=count[0], wall=wall, tau=lam * tau)
    if sol.status == -1:   # "required step size is less than spacing": the last time is the estimate
        y = sol.y[:, -1]
        tail = _tail(mu, y[0], y[1]) if form == "lnv" else 0.0
        return dict(status="stall", nfev=count[0], wall=wall, tau=lam * (sol.t[-1] + tail))
    return dict(status="missed stop", nfev=count[0], wall=wall, tau=math.nan)


def ode_runs(mu, u0, v0, tref, rtols, form: str, cap: int) -> list[dict]:
    rows = []
    for method in METHODS:
        for rtol in rtols:
            rs = [ode_stop_time(method, float(m), float(a), float(b), rtol, form, cap) for m, a, b in zip(mu, u0, v0)]
            err = np.array([abs(r["tau"] / t - 1) for r, t in zip(rs, tref)])
            ok = np.array([r["status"] == "event" for r in rs])
            statuses: dict[str, int] = {}
            for r in rs:
                statuses[r["status"]] = statuses.get(r["status"], 0) + 1
            finite = np.isfinite(err)
            worst = int(np.nanargmax(np.where(finite, err, -1.0))) if finite.any() else -1
            rows.append(dict(method=method, rtol=rtol, form=form, n=len(rs), n_event=int(ok.sum()),
                             statuses=statuses, max_err=float(np.max(err[finite])) if finite.any() else math.nan,
                             max_err_event=float(np.max(err[ok])) if ok.any() else math.nan,
                             wall=float(np.mean([r["wall"] for r in rs])),
                             nfev=float(np.mean([r["nfev"] for r in rs])),
                             worst=(float(mu[worst]), float(u0[worst]), float(v0[worst])) if worst >= 0 else None))
            st = ", ".join(f"{k}×{v}" for k, v in statuses.items())
            log(f"    {form:4s} {method:6s} rtol={rtol:.0e}: max err {rows[-1]['max_err']:.2e}  "
                f"{rows[-1]['wall'] * 1e3:8.1f} ms/τ*  {st}")
    return rows


# ------------------------------------------------------------------ a. error vs cost ----------

def panel(mu_max: float, n: int, n_ode: int, n_raw: int, rtols, raw_rtols, rounds: int, cap: int,
          raw_cap: int, seed: int) -> dict:
    mu, u0, v0 = batch(n, mu_max, seed)
    log(f"panel mu_max = {mu_max:g}: {n} points; exact-law quadrature (the yardstick) ...")
    tref = cn.stop_time(mu, u0, v0, law="exact")
    cands = sm.candidates()
    rows = []
    j = bound_index(mu)
    for key, name, stop, _traj, cost in cands:
        tau = stop(mu, u0, v0)
        err = np.abs(tau / tref - 1)
        err = np.where(np.isfinite(err), err, np.inf)   # a NaN counts as over the bound
        per_point = sm.EXACT_BOUND if key == "exact" else np.array(measured.STOP_TIME[key])[j]
        i = int(np.argmax(err))
        over = np.flatnonzero(err > per_point)
        rows.append(dict(key=key, name=name, cost=cost, max_err=float(err.max()), bound=bound(key, mu_max),
                         worst=(float(mu[i]), float(u0[i]), float(v0[i])), over=over,
                         ratio_pp=float(np.max(err / per_point))))
    log(f"  timing the {len(cands)} candidates, {rounds} interleaved rounds ...")
    x = np.random.default_rng(seed + 1).uniform(0, 1, n)
    fns = {"baseline": lambda: cn.stop_time(mu, u0, v0, law="pade"), **bb.baseline_functions(n, x)}
    # the Padé candidate is the baseline itself (ratio 1 by construction): not timed twice
    fns.update({key: (lambda s=stop: s(mu, u0, v0)) for key, _n, stop, _t, _c in cands if key != "pade"})
    times = ratio_times(fns, "baseline", rounds)
    times["pade"] = times["baseline"]
    for r in rows:
        r.update(s=times[r["key"]]["s"] / n, ratio=times[r["key"]]["ratio"],
                 ratio_median=times[r["key"]]["ratio_median"])
    pade_per = times["baseline"]["s"] / n
    # one τ* per call on the ODE subset (what an ODE solver does): the Python overhead
    sub = slice(0, n_ode)
    one = {law: (lambda law=law: [cn.stop_time(float(m), float(a), float(b), law=law)
                                  for m, a, b in zip(mu[sub], u0[sub], v0[sub])]) for law in ("pade", "exact")}
    one_t = interleaved_times(one, rounds)
    pade_scalar, exact_scalar = (min(one_t[law]) / n_ode for law in ("pade", "exact"))
    log(f"  scipy solve_ivp, (u, ln v) form, on {n_ode} points ...")
    ode = ode_runs(mu[sub], u0[sub], v0[sub], tref[sub], rtols, "lnv", cap)
    log(f"  scipy solve_ivp, raw (u, v) form, on {n_raw} points ...")
    ode += ode_runs(mu[:n_raw], u0[:n_raw], v0[:n_raw], tref[:n_raw], raw_rtols, "raw", raw_cap)
    for r in ode:
        r["ratio"] = r["wall"] / pade_per
    base_ns = {b: times[b]["s"] / n * 1e9 for b in bb.BASELINES if b in times}
    return dict(mu_max=mu_max, n=n, rows=rows, ode=ode, pade_per=pade_per, pade_scalar=pade_scalar, base_ns=base_ns,
                exact_scalar=exact_scalar, rounds=rounds, n_ode=n_ode, n_raw=n_raw, noise=times["_noise"]["s"])


def bound_sweep(n: int, seed: int) -> list[dict]:
    """Measured error / measured bound on random (μ, k0): μ log-uniform in [1e-4, 1] (bound of
    the next grid μ up) and in [1e-6, 1e-4] (bound at 1e-4), k0 in [1e-6, 1e14] and the axes."""
    rng = np.random.default_rng(seed)
    mu = np.concatenate([10 ** rng.uniform(-4, 0, n), 10 ** rng.uniform(-6, -4, n // 4),
                         np.array(gen.MU_GRID), np.array(gen.MU_GRID) * (1 - 1e-9)])
    m = len(mu)
    k0 = np.concatenate([10 ** rng.uniform(-6, 14, m - 80), np.full(40, 0.0), np.full(40, np.inf)])
    u0 = np.where(np.isinf(k0), 0.0, 1.0)
    v0 = np.where(np.isinf(k0), 1.0, mu * np.where(np.isinf(k0), 0.0, k0))
    tref = cn.stop_time(mu, u0, v0, law="exact")
    j = bound_index(mu)
    out = []
    for key, name, stop, _t, _c in sm.candidates():
        if key == "exact":
            continue
        err = np.abs(stop(mu, u0, v0) / tref - 1)
        err = np.where(np.isfinite(err), err, np.inf)   # a NaN counts as over the bound
        b = np.array(measured.STOP_TIME[key])[j]
        r = err / b
        i = int(np.argmax(r))
        out.append(dict(key=key, n=m, max_ratio=float(r[i]), at=(float(mu[i]), float(u0[i]), float(v0[i])),
                        err=float(err[i]), bound=float(b[i]), n_over=int(np.sum(r > 1)),
                        over=[(float(mu[q]), float(u0[q]), float(v0[q]), float(err[q]), float(b[q]))
                              for q in np.flatnonzero(r > 1)[:5]]))
    return out


def reference_check(n: int) -> list[tuple]:
    """The yardstick against the mpmath reference (law="exact"), if the reference supports it."""
    try:
        from contensou_sym import reference
    except ImportError:
        return []
    rng = np.random.default_rng(21)
    rows = []
    for _ in range(n):
        mu, u0, v0 = 10 ** rng.uniform(-4, 0), 10 ** rng.uniform(-3, 3), 10 ** rng.uniform(-3, 3)
        try:
            ref = float(reference.stop_time(mu, u0, v0, law="exact", dps=20))
        except Exception as exc:  # noqa: BLE001 - the reference is optional here
            log(f"  reference.stop_time(law='exact') unavailable: {type(exc).__name__}: {exc}")
            return rows
        rows.append((mu, u0, v0, abs(float(cn.stop_time(mu, u0, v0, law="exact")) / ref - 1)))
    return rows


def chart_cost_error(panels: list[dict], out: Path, refchk: list[tuple]) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    FLOOR, FAIL = 1e-17, 3.0
    fig, axes = plt.subplots(1, len(panels), figsize=(7.2 * len(panels), 7.6), sharey=True)
    cmap = plt.get_cmap("tab10")
    for ax, p in zip(np.atleast_1d(axes), panels):
        # labels: right of the points, spread apart vertically (≥ 0.6 decades) where they crowd
        ys = {r["key"]: math.log10(max(r["max_err"], FLOOR)) for r in p["rows"]}
        order = sorted(p["rows"], key=lambda r: (-ys[r["key"]]))
        placed: dict[str, float] = {}
        for r in order:
            y = ys[r["key"]]
            near = [placed[o["key"]] for o in order if o["key"] in placed
                    and abs(math.log10(o["ratio"] / r["ratio"])) < 0.8]
            while any(abs(y - q) < 0.6 for q in near):
                y -= 0.05
            placed[r["key"]] = y
        for i, r in enumerate(p["rows"]):
            c = cmap(i % 10)
            e = max(r["max_err"], FLOOR)
            ax.plot([r["ratio"]], [e], "o", color=c, ms=8, zorder=3)
            ax.plot([r["ratio"], r["ratio"]], [e, max(r["bound"], FLOOR)], "-", color=c, lw=0.8)
            ax.plot([r["ratio"]], [max(r["bound"], FLOOR)], "_", color=c, ms=12, mew=2)
            lab = short(r["key"]) + (" (the yardstick: 0)" if r["key"] == "exact" else "")
            if r["key"] == "exact" and refchk:
                er = max(max(q[3] for q in refchk), FLOOR)
                ax.plot([r["ratio"]], [er], "*", color=c, ms=12, zorder=3)
                ax.annotate(f"vs mpmath reference ({len(refchk)} points)", (r["ratio"], er),
                            xytext=(r["ratio"] * 1.6, er), fontsize=7, va="center", color=c)
            ax.annotate(lab, (r["ratio"], e), xytext=(r["ratio"] * 1.6, 10 ** placed[r["key"]]), fontsize=7,
                        va="center", color=c, arrowprops=dict(arrowstyle="-", color=c, lw=0.5))
        for j, m in enumerate(METHODS):
            for form, ls, mk in (("lnv", "-", "s"), ("raw", ":", "^")):
                rs = [r for r in p["ode"] if r["method"] == m and r["form"] == form]
                good = [r for r in rs if r["n_event"] == r["n"]]
                part = [r for r in rs if 0 < r["n_event"] < r["n"] or (r["n_event"] == 0 and np.isfinite(r["max_err"]))]
                bad = [r for r in rs if not np.isfinite(r["max_err"])]
                col = plt.get_cmap("Dark2")(j)
                if good:
                    ax.plot([r["ratio"] for r in good], [max(r["max_err"], FLOOR) for r in good], ls + mk,
                            color=col, ms=5, mfc=col if form == "lnv" else "none")
                if part:   # some runs stalled or failed: max error over those with an estimate
                    ax.plot([r["ratio"] for r in part], [max(r["max_err"], FLOOR) for r in part], mk,
                            color=col, ms=7, mfc="none", mew=1.5)
                if bad:
                    ax.plot([r["ratio"] for r in bad], [FAIL] * len(bad), "x", color=col, ms=7, mew=1.5)
        ax.axhline(1.0, color="0.6", lw=0.6)
        ax.text(1.02, FAIL, "no τ* (cap / event failed)", transform=ax.get_yaxis_transform(), fontsize=7,
                va="center")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(FLOOR / 3, 30)
        ax.set_xlabel("time per τ* / Padé closed form (same batch, same run)")
        ax.set_title(f"μ ≤ {p['mu_max']:g}: candidates on {p['n']} (μ, u0, v0), scipy on "
                     f"{p['n_ode']} ((u, ln v)) and {p['n_raw']} (raw)", fontsize=9)
        ax.grid(True, which="major", lw=0.3)
    np.atleast_1d(axes)[0].set_ylabel(f"max relative error of τ* vs exact-law quadrature (0 plotted at {FLOOR:g})")
    handles = [Line2D([], [], marker="o", ls="", color="k", label="slip_models candidate (measured)"),
               Line2D([], [], marker="_", ls="", color="k", ms=12, mew=2, label="its measured bound (slip_model)")]
    handles += [Line2D([], [], marker="s", ls="-", color=plt.get_cmap("Dark2")(j), label=f"{m}, (u, ln v)")
                for j, m in enumerate(METHODS)]
    handles += [Line2D([], [], marker="^", ls=":", mfc="none", color="0.3", label="raw (u, v), event u = 0"),
                Line2D([], [], marker="o", ls="", mfc="none", mew=1.5, color="0.3", ms=7,
                       label="hollow, larger: some runs stalled or failed (max over the rest)"),
                Line2D([], [], marker="x", ls="", color="0.3", label="no τ* at all")]
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=8, frameon=False)
    rt = sorted({r["rtol"] for p in panels for r in p["ode"]})
    fig.suptitle("Slip time τ* of the sphere under the exact law: error against cost "
                 f"(scipy at rtol {', '.join(f'{x:.0e}' for x in reversed(rt))})")
    fig.tight_layout(rect=(0, 0.09, 1, 0.96))
    pth = out / "slip_models_cost_error.png"
    fig.savefig(pth, dpi=120)
    plt.close(fig)
    return pth


# ------------------------------------------------------------------ b. Padé bias ---------------

def _orbit_exact(mu: float, u0: float, v0: float, ks: np.ndarray, iters: int = 64):
    """(u, v) on the exact-law orbit where k = v/(μu) ≈ ks: bisection in τ on trajectory(law="exact")."""
    T = float(cn.stop_time(mu, u0, v0, law="exact"))
    lo, hi = np.zeros_like(ks), np.full_like(ks, T)
    for _ in range(iters):
        mid = 0.5 * (lo + hi)
        u, v = cn.trajectory(mu, u0, v0, mid, law="exact")
        with np.errstate(divide="ignore", invalid="ignore"):
            k = np.where(u > 0, v / (mu * u), 0.0)
        ahead = k > ks
        lo, hi = np.where(ahead, mid, lo), np.where(ahead, hi, mid)
    return cn.trajectory(mu, u0, v0, lo, law="exact")


def u_on_exact_orbit(mu: float, u0: float, k0: float, k: float) -> float:
    """u(k) on the exact-law orbit, independently: u0 exp(−∫_k^k0 α(t) dln t), α = 5μ²tM/(7F − 5μ²tM)
    (scipy quad in ln t with numeric.friction; a check of the orbit from trajectory())."""
    from scipy.integrate import quad

    def alpha(s):
        t = math.exp(s)
        F, M = (float(x) for x in cn.friction(t))
        return 5 * mu**2 * t * M / (7 * F - 5 * mu**2 * t * M)

    a, b = math.log(k), math.log(k0)
    pts = [0.0] if a < 0 < b else None
    val, _ = quad(alpha, a, b, points=pts, epsabs=0, epsrel=1e-13, limit=200)
    return u0 * math.exp(-val)


def pade_bias(n_mu: int, n_k: int, out: Path, wide: tuple[int, int] = (161, 801), n_orbit: int = 200,
              iters: int = 64) -> dict:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    log("Padé bias: heat map over (μ, k0) ...")
    mus, ks = np.logspace(-4, 0, n_mu), np.logspace(-4, 8, n_k)
    M, K = np.meshgrid(mus, ks, indexing="ij")
    with np.errstate(all="ignore"):
        d = cn.stop_time(M, 1.0, M * K, law="pade") / cn.stop_time(M, 1.0, M * K, law="exact") - 1
    # the maxima: μ = 0.3 and overall, on a denser and wider k0 range
    kw = np.logspace(-6, 14, 5 * wide[1])
    d03 = cn.stop_time(0.3, 1.0, 0.3 * kw, law="pade") / cn.stop_time(0.3, 1.0, 0.3 * kw, law="exact") - 1
    i03 = int(np.argmax(np.abs(d03)))
    mw = np.logspace(-4, 0, wide[0])
    MW, KW = np.meshgrid(mw, np.logspace(-6, 14, wide[1]), indexing="ij")
    dw = cn.stop_time(MW, 1.0, MW * KW, law="pade") / cn.stop_time(MW, 1.0, MW * KW, law="exact") - 1
    iw = np.unravel_index(int(np.argmax(np.abs(dw))), dw.shape)
    per_mu = [(float(m), float(np.max(np.abs(row))), float(KW[i, int(np.argmax(np.abs(row)))]))
              for i, (m, row) in enumerate(zip(mw, dw))]
    res = dict(min=float(np.min(dw)), max_03=float(d03[i03]), k_03=float(kw[i03]),
               exact_over_pade_03=float(1 / (1 + d03[i03]) - 1), max=float(dw[iw]), at=(float(MW[iw]), float(KW[iw])),
               per_mu=per_mu, orbit=[])
    log("Padé bias: orbits at equal v/u ...")
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(17, 6.0), gridspec_kw=dict(width_ratios=[1.25, 1, 1]))
    pos = np.where(d > 0, d, np.nan)
    pm = a1.pcolormesh(ks, mus, pos, norm=LogNorm(vmin=1e-9, vmax=1), cmap="viridis", shading="nearest")
    cs = a1.contour(ks, mus, d, levels=[1e-6, 1e-4, 1e-2, 0.05, 0.2], colors="w", linewidths=0.8)
    if (d <= 0).any():
        a1.contourf(ks, mus, (d <= 0).astype(float), levels=[0.5, 1.5], colors="none", hatches=["xx"])
    a1.set_xscale("log")
    a1.set_yscale("log")
    a1.set_xlabel("k0 = v0/(μ u0)")
    a1.set_ylabel("μ = ε/R")
    a1.set_title("τ*_Padé/τ*_exact − 1  (Padé closed form vs exact law)", fontsize=10)
    cb = fig.colorbar(pm, ax=a1, label="τ*_Padé/τ*_exact − 1 (white: contours 1e-6, 1e-4, 1e-2, 0.05, 0.2)")
    cb.add_lines(cs)
    a1.plot([res["k_03"]], [0.3], "r+", ms=12, mew=2)
    a1.annotate(f"{100 * res['max_03']:.1f} % at μ = 0.3", (res["k_03"], 0.3), xytext=(1e3, 0.15), color="r",
                fontsize=9, arrowprops=dict(arrowstyle="-", color="r"))
    a1.plot([res["at"][1]], [res["at"][0]], "rx", ms=10, mew=2)
    a1.annotate(f"max {100 * res['max']:.1f} % (μ = {res['at'][0]:g}, k0 = {res['at'][1]:.2g})",
                (res["at"][1], res["at"][0]), xytext=(1e-3, 0.45), color="r", fontsize=9)
    k0, kk = 1e4, np.logspace(-6, 4, n_orbit + 1)[:-1]
    for i, mu in enumerate((0.01, 0.1, 0.3, 1.0)):
        u0, v0 = 1.0, mu * k0
        ue, ve = _orbit_exact(mu, u0, v0, kk, iters)
        keep = (ue > 0) & (ve > 0)
        ue, ve = ue[keep], ve[keep]
        kx = ve / (mu * ue)
        up, _ = nsphere.orbit(mu, u0, v0, ve / ue)   # Padé orbit through the same (u0, v0), at v/u
        rel = up / ue - 1
        chk = max(abs(u_on_exact_orbit(mu, u0, k0, float(kx[q])) / ue[q] - 1) for q in np.linspace(0, len(kx) - 1, 6).astype(int))
        res["orbit"].append((mu, float(np.max(np.abs(rel))), float(kx[int(np.argmax(np.abs(rel)))]),
                             float(kx[0]), float(ue[0]), float(up[0]), float(chk)))
        col = f"C{i}"
        a2.semilogx(kx, ue / u0, "-", color=col, label=f"μ = {mu:g}, exact law")
        a2.semilogx(kx, up / u0, "--", color=col, label=f"μ = {mu:g}, Padé")
        a3.loglog(kx, np.maximum(np.abs(rel), 1e-17), "-", color=col, label=f"μ = {mu:g}")
    a2.set_xlabel("k = v/(μu) along the orbit (time runs right to left)")
    a2.set_ylabel("u/u0")
    a2.set_title("orbits through (u0, v0) = (1, 1e4 μ)", fontsize=10)
    a2.legend(fontsize=7, ncol=4, loc="upper center", bbox_to_anchor=(0.5, -0.16))
    a3.set_xlabel("k = v/(μu) (exact-law orbit)")
    a3.set_ylabel("|u_Padé/u_exact − 1| at the same v/u")
    a3.set_title("orbit difference at equal v/u", fontsize=10)
    a3.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=4)
    a3.grid(True, lw=0.3)
    fig.tight_layout()
    pth = out / "pade_bias.png"
    fig.savefig(pth, dpi=120)
    plt.close(fig)
    res["png"] = pth
    return res


# ------------------------------------------------------------------ c. which model wins --------

def region(out: Path, n: int) -> tuple[Path, list[str]]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch

    log("which model wins: slip_model over (mu_max, tol) ...")
    keys = [c[0] for c in sm.candidates()]
    mus, tols = np.logspace(-4, 0, n), np.logspace(-13, -1, n)
    grid = np.array([[keys.index(cn.slip_model(float(t), float(m)).key) for m in mus] for t in tols])
    used = sorted(set(grid.ravel().tolist()))
    colours = plt.get_cmap("tab10")
    cmap = ListedColormap([colours(i % 10) for i in range(len(keys))])
    fig, ax = plt.subplots(figsize=(9.5, 6))
    ax.pcolormesh(mus, tols, grid, cmap=cmap, norm=BoundaryNorm(np.arange(len(keys) + 1) - 0.5, len(keys)),
                  shading="nearest")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("mu_max (largest μ = ε/R of the scene)")
    ax.set_ylabel("tol (relative error of τ*)")
    ax.set_title("The model numeric.slip_model(tol, mu_max) returns (cheapest within tol)")
    ax.legend(handles=[Patch(color=colours(i % 10), label=short(keys[i])) for i in used],
              loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8)
    never = [short(keys[i]) for i in range(len(keys)) if i not in used]
    if never:
        ax.text(1.02, 0.45, "never returned\n(on this grid):\n" + "\n".join(never), transform=ax.transAxes,
                fontsize=8, va="top")
    fig.tight_layout()
    pth = out / "slip_models_region.png"
    fig.savefig(pth, dpi=120)
    plt.close(fig)
    cols = (1e-3, 0.01, 0.05, 0.3, 1.0)
    md = ["| tol \\ mu_max | " + " | ".join(f"{m:g}" for m in cols) + " |", "|---" * (len(cols) + 1) + "|"]
    for e in range(1, 13):
        tol = 10.0 ** -e
        cells = []
        for m in cols:
            s = cn.slip_model(tol, m)
            cells.append(f"{short(s.key)} ({s.max_error:.1e})")
        md.append(f"| 1e-{e} | " + " | ".join(cells) + " |")
    md += ["", "Never returned on the " + f"{n}×{n} grid of the chart: " + (", ".join(never) if never else "none") + "."]
    return pth, md


# ------------------------------------------------------------------ d. speed of the exact path -

def speed(n: int, rounds: int) -> dict:
    log(f"speed: stop_time / trajectory on {n} values, {rounds} interleaved rounds ...")
    mu, u0, v0 = batch(n, 1.0, 7)
    rng = np.random.default_rng(8)
    tau = rng.uniform(0, 1, n) * cn.stop_time(mu, u0, v0, law="exact")
    x = rng.uniform(0, 1, n)
    lw = cn.law(1e-3)
    fns = {**bb.baseline_functions(n, x),
           "stop_time pade": lambda: cn.stop_time(mu, u0, v0, law="pade"),
           "stop_time exact": lambda: cn.stop_time(mu, u0, v0, law="exact"),
           "stop_time law(1e-3)": lambda: cn.stop_time(mu, u0, v0, law=lw),
           "trajectory pade": lambda: cn.trajectory(mu, u0, v0, tau, law="pade"),
           "trajectory exact": lambda: cn.trajectory(mu, u0, v0, tau, law="exact"),
           "trajectory law(1e-3)": lambda: cn.trajectory(mu, u0, v0, tau, law=lw)}
    t = ratio_times(fns, "stop_time pade", rounds)
    return dict(n=n, rounds=rounds, t=t, law=lw.name)


# ------------------------------------------------------------------ the report -----------------

def _fmt_pt(p) -> str:
    return "(" + ", ".join(f"{x:.6g}" for x in p) + ")"


def report(panels, sweep, refchk, bias, region_md, sp, out: Path, args) -> str:
    md = ["# Slip-phase models of the sphere: error, cost, the Padé bias, which model wins", "",
          f"`python benchmarks/bench_slip_models.py{' --quick' if args.quick else ''}`; backend {cn.backend()}; "
          "yardstick: the float64 exact-law quadrature `numeric.stop_time(law=\"exact\")`.  Costs are ratios to "
          "the Padé closed form `numeric.stop_time(law=\"pade\")` timed in the same run on the same batch "
          "(interleaved rounds; fastest rounds, and in brackets the median of the per-round ratios), and to the two "
          "baselines of `bench_baselines` timed in the same rounds on as many values.", "", bb.machine_sentence(), ""]
    if refchk:
        md.append(f"Yardstick against `reference.stop_time(law=\"exact\", dps=20)` on {len(refchk)} random (μ, u0, v0): "
                  f"max rel. difference {max(r[3] for r in refchk):.2e}.")
    else:
        md.append("(Yardstick not re-checked against `reference.stop_time(law=\"exact\")` in this run: --quick, or the "
                  "reference is not available.)")
    md.append("")
    for p in panels:
        best = [r for r in p["ode"] if r["n_event"] == r["n"]]
        md += [f"## a. μ ≤ {p['mu_max']:g}", "",
               f"{p['n']} points, μ log-uniform in [1e-4, {p['mu_max']:g}], u0, v0 log-uniform in [1e-3, 1e3].  "
               f"Padé closed form: {p['pade_per'] * 1e6:.2f} µs per τ* in the batch "
               "({:.0f}× np.arcsin, {:.0f}× the reference loop), ".format(*bb.ratios(p['pade_per'] * 1e9, p['base_ns']))
               + f"{p['pade_scalar'] * 1e6:.0f} µs per τ* one call at a time "
               f"({p['pade_scalar'] / p['pade_per']:.0f}× the batch); the exact-law quadrature one call at a time: "
               f"{p['exact_scalar'] * 1e6:.0f} µs ({p['exact_scalar'] / p['pade_scalar']:.2f}× the Padé one call at a time).  "
               f"Noise: the baseline, timed first and last in every round, differs by {100 * (p['noise'] - 1):.0f} % "
               "between the two positions (fastest rounds).", ""]
        md += bb.speed_header(p["base_ns"], f"{p['n']} values (np.arcsin on uniform x in [0, 1])",
                              f"fastest of {p['rounds']} interleaved rounds", machine_line=False, per="τ*")
        md += ["", "| model | max rel. error of τ* | at (μ, u0, v0) | measured bound (slip_model) | max err/bound per point "
               "| time / Padé | × np.arcsin | × ref. loop | deterministic `.cost` | `.cost` / Padé's "
               "| vs cheapest scipy at ≤ this error |",
               "|---|---|---|---|---|---|---|---|---|---|---|"]
        pade_cost = next(r["cost"] for r in p["rows"] if r["key"] == "pade")
        for r in p["rows"]:
            ok = [o for o in best if o["max_err"] <= max(r["max_err"], 1e-16)]
            cheap = min(ok, key=lambda o: o["wall"]) if ok else None
            vs = (f"{r['ratio'] / cheap['ratio']:.2g} ({cheap['method']} rtol {cheap['rtol']:.0e})" if cheap
                  else "no scipy run that accurate")
            md.append(f"| {r['name']} | {r['max_err']:.2e} | {_fmt_pt(r['worst'])} | {r['bound']:.2g} | "
                      f"{r['ratio_pp']:.2f} | {r['ratio']:.3g} ({r['ratio_median']:.3g}) | "
                      f"{bb.ratio_cells(r['s'] * 1e9, p['base_ns'])} | {r['cost']} | "
                      f"{r['cost'] / pade_cost:.3g} | {vs} |")
        md += ["", f"scipy `solve_ivp` on (2.6) under the exact law (RHS: `numeric.friction`, one scalar call per "
               f"evaluation), {p['n_ode']} points ((u, ln v)) / {p['n_raw']} points (raw): max error over the runs "
               "that returned a τ*, mean wall time and RHS evaluations per τ*.", "",
               "| form | method | rtol | max rel. error | time / Padé (batch) | × np.arcsin | × ref. loop | RHS evals "
               "| outcome | worst (μ, u0, v0) |",
               "|---|---|---|---|---|---|---|---|---|---|"]
        for r in p["ode"]:
            form = "(u, ln v), event k = 1e-8" if r["form"] == "lnv" else "raw (u, v), event u = 0"
            st = ", ".join(f"{k} {v}" for k, v in r["statuses"].items())
            md.append(f"| {form} | {r['method']} | {r['rtol']:.0e} | {r['max_err']:.2e} | {r['ratio']:.3g} | "
                      f"{bb.ratio_cells(r['wall'] * 1e9, p['base_ns'])} | "
                      f"{r['nfev']:.0f} | {st} | {_fmt_pt(r['worst']) if r['worst'] else ''} |")
        if best:
            b = min(best, key=lambda o: (o["max_err"], o["wall"]))
            ex = next(r for r in p["rows"] if r["key"] == "exact")
            md += ["", f"Most accurate scipy run with an event on every point: {b['method']} rtol {b['rtol']:.0e}, "
                   f"max error {b['max_err']:.2e}, {b['ratio']:.3g}× the Padé closed form per τ*; the exact-law "
                   f"quadrature is {b['ratio'] / ex['ratio']:.3g}× cheaper per τ* in a batch "
                   f"(and {b['wall'] / p['exact_scalar']:.3g}× with one call per τ*, as an ODE solver is called).  "
                   f"Cheapest scipy run with an event on every point: "
                   + (lambda c: f"{c['method']} rtol {c['rtol']:.0e}, {c['ratio']:.3g}× Padé, max error {c['max_err']:.2e}.")(
                       min(best, key=lambda o: o["wall"]))]
        over = [r for r in p["rows"] if r["over"].size]
        md += ["", "Measured error above the measured per-point bound: " + (
            "none." if not over else "; ".join(f"{r['name']}: {r['over'].size} points" for r in over)), ""]
    md += ["## a'. Certified bounds against a dense random (μ, k0) sweep", "",
           f"{sweep[0]['n']} points: μ log-uniform in [1e-4, 1] (bound of the next grid μ up, as `slip_model`) and "
           "[1e-6, 1e-4] (bound at 1e-4), the grid μ and just below, k0 log-uniform in [1e-6, 1e14], and both axes; "
           "u0 = 1, v0 = μk0 (the error depends on μ and k0 only).", "",
           "| model | max error/bound | there: error | bound | (μ, u0, v0) | points over the bound |",
           "|---|---|---|---|---|---|"]
    for r in sweep:
        md.append(f"| {short(r['key'])} | {r['max_ratio']:.3f} | {r['err']:.3e} | {r['bound']:.3g} | {_fmt_pt(r['at'])} | "
                  f"{r['n_over']}" + ("" if not r["over"] else " e.g. " + "; ".join(_fmt_pt(o) for o in r["over"])) + " |")
    md += ["", "## b. Bias of the Padé law (closed form) against the exact law", "",
           f"τ*_Padé/τ*_exact − 1 ranges over [{bias['min']:.2e}, {bias['max']:.4f}] for μ ∈ [1e-4, 1], "
           f"k0 ∈ [1e-6, 1e14] (the Padé law always overestimates τ*).  Largest: {bias['max']:.4f} at "
           f"μ = {bias['at'][0]:g}, k0 = {bias['at'][1]:.3g}.  At μ = 0.3: {bias['max_03']:.4f} at k0 = "
           f"{bias['k_03']:.3g} (i.e. τ*_exact/τ*_Padé − 1 = {bias['exact_over_pade_03']:.4f}).", "",
           "| μ | max τ*_Padé/τ*_exact − 1 | at k0 |", "|---|---|---|"]
    for m, v, k in bias["per_mu"][::(len(bias["per_mu"]) - 1) // 8]:
        md.append(f"| {m:.3g} | {v:.3e} | {k:.3g} |")
    for m, v, k in bias["per_mu"]:
        if abs(m - 0.3) / 0.3 < 0.02:
            md.append(f"| {m:.3g} | {v:.3e} | {k:.3g} |")
    md += ["", "Orbits from (u0, v0) = (1, 1e4 μ), points of the exact-law orbit by bisection in τ on "
           "`trajectory(law=\"exact\")`, the Padé orbit `numeric.sphere.orbit` at the same v/u:", "",
           "| μ | max \\|u_Padé/u_exact − 1\\| at equal v/u | at k | end point: k | u_exact/u0 | u_Padé/u0 "
           "| check: u_exact vs quad of α(k)/k (6 points) |", "|---|---|---|---|---|---|---|"]
    for mu, v, k, kl, ue, up, chk in bias["orbit"]:
        md.append(f"| {mu:g} | {v:.3e} | {k:.3g} | {kl:.2g} | {ue:.6g} | {up:.6g} | {chk:.1e} |")
    md += ["", "## c. Which model `slip_model(tol, mu_max)` returns (with its measured bound)", ""] + region_md
    md += ["", "Labels: " + "; ".join(f"{short(k)} = {n}" for k, n, *_ in sm.candidates()) + ".", ""]
    t = sp["t"]
    md += ["## d. Speed of the float64 exact-law path", "",
           f"{sp['n']} values (μ log-uniform in [1e-4, 1], u0, v0 log-uniform in [1e-3, 1e3], τ uniform in "
           f"(0, τ*)), {sp['rounds']} interleaved rounds; `law(1e-3)` = {sp['law']}.", ""]
    base = {b: t[b]["s"] / sp["n"] * 1e9 for b in bb.BASELINES if b in t}
    md += bb.speed_header(base, f"{sp['n']} values (np.arcsin on uniform x in [0, 1])",
                          f"fastest of {sp['rounds']} interleaved rounds", machine_line=False)
    md += ["", "| call | µs per value | / Padé closed form (same function) | × np.arcsin | × ref. loop |",
           "|---|---|---|---|---|"]
    for nm, v in t.items():
        if nm in bb.BASELINES or nm == "_noise":
            continue
        fam = "stop_time" if nm.startswith("stop_time") else "trajectory"
        md.append(f"| `{nm}` | {v['s'] / sp['n'] * 1e6:.3g} | {v['s'] / t[fam + ' pade']['s']:.3g} "
                  f"| {bb.ratio_cells(v['s'] / sp['n'] * 1e9, base)} |")
    md.append(f"\nNoise: "
              f"`stop_time pade`, timed first and last in every round, differs by {100 * (t['_noise']['s'] - 1):.0f} % "
              "between the two positions (fastest rounds).")
    text = "\n".join(md) + "\n"
    (out / "slip_models.md").write_text(text, encoding="utf-8")
    return text


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="small batches (about a minute)")
    ap.add_argument("--out", default="benchmarks/figures", help="output directory (default benchmarks/figures)")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    q = args.quick
    cfg = dict(n=1000 if q else 4000, n_ode=2 if q else 10, n_raw=1 if q else 3,
               rtols=(1e-5, 1e-9) if q else (1e-4, 1e-7, 1e-10), raw_rtols=(1e-6,) if q else (1e-6, 1e-10),
               rounds=3 if q else 9, cap=20_000, raw_cap=3_000 if q else 10_000)
    panels = [panel(m, seed=100 + i, **cfg) for i, m in enumerate(PANELS)]
    log("reference check ...")
    refchk = reference_check(0 if q else 6)
    chart = chart_cost_error(panels, out, refchk)
    log("bound sweep ...")
    sweep = bound_sweep(1000 if q else 30000, 5)
    bias = pade_bias(41 if q else 81, 61 if q else 121, out, wide=(41, 201) if q else (161, 801),
                     n_orbit=60 if q else 200, iters=40 if q else 64)
    reg_png, reg_md = region(out, 30 if q else 160)
    sp = speed(2000 if q else 10_000, 3 if q else 7)
    text = report(panels, sweep, refchk, bias, reg_md, sp, out, args)
    print(text)
    log(f"wrote {out / 'slip_models.md'}, {chart}, {bias['png']}, {reg_png}  ({time.perf_counter() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
