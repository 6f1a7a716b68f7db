"""Speed and accuracy of every way of computing the friction law, on the same points.

The reference for every method is the derived closed form of :mod:`contensou_sym.contact`
evaluated in mpmath with guard digits growing with k (40 + 4·log10 k + 20: the k > 1 branch
loses about 4·log10 k digits to cancellation), and for k ≥ 1e8 the series of the closed form in
1/k (``sympy.series``, 14 orders) at 60 digits; k = ∞ takes the exact limits.  None of the
generated code is used for the reference.

Methods: the generated stable code (numba and NumPy paths), the Padé fits (1.4)/(1.6), a plain
``lambdify`` of the closed forms, the truncated large-k series alone, mpmath closed form at 15
and 30 digits, mpmath 1-D quadrature of the θ-integrals, the 2-D first-principles reference
(``contensou_sym.reference`` when present) and scipy ``dblquad`` of the first-principles
integral.  ``contensou-sym bench [--quick]`` prints a table and writes PNG charts.

Every time is also given as ratios to the two baselines of :mod:`contensou_sym.bench_baselines`
(``np.arcsin`` and the reference loop) timed in the same run on the same number of values with the
same statistic, under a header naming the machine.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Callable

import mpmath as mp
import numpy as np
import sympy as sp

from . import bench_baselines as bb
from ..derive import contact
from ..verification.oracle import LIMITS, QUANTITIES, references, sample_points, ulp_error
from ..derive.symbols import k as K

__all__ = ["interleaved_times", "speed_ratios", "speed_table",
           "run", "main"]

# ------------------------------------------------------------------ the methods ------------------

def _lambdify_plain(name: str) -> Callable:
    inner, outer = contact.branches(name)
    f = sp.lambdify(K, sp.Piecewise((inner, K <= 1), (outer, True)), "numpy")

    def run_(ks):
        with np.errstate(all="ignore"):
            return np.asarray(f(ks), dtype=float)
    return run_


def _mp_closed(name: str, dps: int) -> Callable:
    inner, outer = contact.branches(name)
    f_in, f_out = sp.lambdify(K, inner, "mpmath"), sp.lambdify(K, outer, "mpmath")

    def run_(ks):
        out = []
        with mp.workdps(dps):
            for x in ks:
                if math.isinf(x):
                    out.append(float(LIMITS[name]))
                    continue
                try:
                    out.append(float(f_in(mp.mpf(x)) if x <= 1 else f_out(mp.mpf(x))))
                except Exception:  # noqa: BLE001 - a breakdown is a result here
                    out.append(math.nan)
        return np.array(out)
    return run_


def _mp_quad1d(name: str) -> Callable:
    density = {"force": contact.force_density, "moment": contact.moment_density,
               "moment_about_ic": contact.moment_about_ic_density}[name]()
    fd = sp.lambdify((contact.theta, K), density, "mpmath")

    def run_(ks):
        out = []
        with mp.workdps(20):
            for x in ks:
                if math.isinf(x):
                    out.append(float(LIMITS[name]))
                    continue
                kk = mp.mpf(x)
                if x <= 1:
                    v = mp.quad(lambda t: fd(t, kk), [0, mp.pi])
                else:
                    ts = mp.asin(1 / kk)
                    v = mp.quad(lambda t: fd(t, kk), [-ts, 0, ts])
                out.append(float(v))
        return np.array(out)
    return run_


def _reference_2d(name: str) -> Callable | None:
    try:
        from .. import reference as ref
        from ..reference.law import clear_cache
    except ImportError:
        return None
    fn = getattr(ref, name, None)
    if fn is None:
        return None

    def run_(ks):
        # the reference caches one quadrature for F, M and M_h: clear it so each is timed cold
        clear_cache()
        return np.array([float(fn(float(x), dps=20)) if not math.isinf(x) else float(LIMITS[name])
                         for x in ks])
    return run_


def _scipy_dblquad(name: str) -> Callable:
    """scipy dblquad of the first-principles integral over the disk (polar about the centre)."""
    from scipy.integrate import dblquad

    def integrand(r, phi, kk):
        # point P = C + r(cos φ, sin φ), I at distance k along −x from C: P − I = (k + r cos φ, r sin φ)
        px, py = kk + r * math.cos(phi), r * math.sin(phi)
        d = math.hypot(px, py)
        if d == 0:
            return 0.0
        sigma = 3 / (2 * math.pi) * math.sqrt(max(1 - r * r, 0.0))
        if name == "force":  # component of −(slip direction) along the slip of C (+y)
            return sigma * px / d * r
        if name == "moment":  # lever about C
            return sigma * r * (r + kk * math.cos(phi)) / d * r
        return sigma * d * r

    def run_(ks):
        out = []
        for x in ks:
            if math.isinf(x):
                out.append(float(LIMITS[name]))
                continue
            v, _ = dblquad(integrand, 0, 2 * math.pi, 0, 1, args=(float(x),), epsabs=1e-13, epsrel=1e-13)
            out.append(v)
        return np.array(out)
    return run_


def methods(name: str) -> dict[str, tuple[Callable, int]]:
    """method → (function of a float array, how many points it gets: 0 = all)."""
    import contensou_sym.numeric as cn
    from ..numeric import _friction_generated as g

    gen = {"force": cn.force, "moment": cn.moment, "moment_about_ic": cn.moment_about_ic}[name]

    def numpy_path(ks):
        with np.errstate(all="ignore"):
            return getattr(g, f"{name}_array")(np.ascontiguousarray(ks, dtype=float))[0]

    out: dict[str, tuple[Callable, int]] = {
        "generated (numba)" if cn.backend() == "numba" else "generated": (gen, 0),
        "generated, NumPy path": (numpy_path, 0),
        "lambdify closed form": (_lambdify_plain(name), 0),
    }
    if name in ("force", "moment"):
        out["Padé (1.4)/(1.6)"] = ({"force": cn.force_pade, "moment": cn.moment_pade}[name], 0)
    out["mpmath closed form, 15 digits"] = (_mp_closed(name, 15), 2000)
    out["mpmath closed form, 30 digits"] = (_mp_closed(name, 30), 2000)
    out["mpmath quad, 1-D θ-integral"] = (_mp_quad1d(name), 60)
    ref2 = _reference_2d(name)
    if ref2 is not None:
        out["reference.py 2-D quadrature"] = (ref2, 12)
    out["scipy dblquad, first principles"] = (_scipy_dblquad(name), 12)
    return out


def _time_per_value(fn: Callable, ks: np.ndarray, rounds: int) -> float:
    best = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        fn(ks)
        best.append(time.perf_counter() - t0)
    return float(np.median(best)) / len(ks) * 1e9


TIMING_N = 100_000   # the accuracy table's cost: log-uniform k in [1e-3, 1e3], seed 2


def _timing_k(n: int = TIMING_N) -> np.ndarray:
    return 10 ** np.random.default_rng(2).uniform(-3, 3, n)


def table_baselines() -> dict[str, float]:
    """ns/value of both baselines as the accuracy table times its fast methods: the median of 5
    rounds on :data:`TIMING_N` values (np.arcsin on min(k, 1/k) of the table's timing k)."""
    k = _timing_k()
    fns = bb.baseline_functions(k.size, np.minimum(k, 1 / k))
    for f in fns.values():
        f()
    return {nm: _time_per_value(lambda _, f=f: f(), k, 5) for nm, f in fns.items()}


def accuracy_table(ks: np.ndarray, name: str, progress=print) -> dict[str, dict]:
    """For each method: ns per value, max and mean ulp error, and where it exceeds 3 ulp."""
    refs = references(name, ks)
    res = {}
    for meth, (fn, npts) in methods(name).items():
        idx = np.arange(len(ks)) if npts == 0 else np.unique(np.linspace(0, len(ks) - 1, npts).astype(int))
        sub = ks[idx]
        progress(f"  {name:<16s} {meth:<34s} on {len(sub)} points ...")
        vals = np.asarray(fn(sub), dtype=float)
        err = ulp_error(vals, [refs[i] for i in idx])
        bad = sub[err > 3]
        where = "nowhere" if bad.size == 0 else f"{bad.size} pts, k in [{bad.min():.3g}, {bad.max():.3g}]"
        # cost on the same standard input for every method: log-uniform k in [1e-3, 1e3]
        timing_k = _timing_k(TIMING_N if npts == 0 else min(npts, 200))
        res[meth] = {"k": sub, "err": err, "max": float(np.max(err)), "mean": float(np.mean(err[np.isfinite(err)])) if np.isfinite(err).any() else math.inf,
                     "where": where, "ns": _time_per_value(fn, timing_k, 5 if npts == 0 else 1)}
    return res


DECADE_BINS = ([-324, -308] + list(range(-300, -30, 30)) + list(range(-30, -3, 3)) + list(range(-3, 3))
               + list(range(3, 30, 3)) + list(range(30, 301, 30)))


def per_decade(ks: np.ndarray, err: np.ndarray) -> list[tuple[str, float, float, int]]:
    """(range of k, max ulp, mean ulp, count): one row per decade on [1e-3, 1e3], wider bins
    (3 then 30 decades) outside, plus k = 0, k = inf and 1 ± 1e-2."""
    rows = []
    for lo, hi in zip(DECADE_BINS[:-1], DECADE_BINS[1:]):
        m = (ks >= 10.0**lo) & (ks < 10.0**hi)
        if m.any():
            rows.append((f"[1e{lo}, 1e{hi})", float(err[m].max()), float(err[m].mean()), int(m.sum())))
    for label, m in (("k = 0", ks == 0), ("k = inf", np.isinf(ks)), ("1 ± 1e-2", np.abs(ks - 1) < 1e-2)):
        if m.any():
            rows.append((label, float(err[m].max()), float(err[m].mean()), int(m.sum())))
    return rows


def interleaved_times(fns: dict[str, Callable[[], object]], rounds: int,
                      reps: int | dict[str, int] = 1) -> dict[str, list[float]]:
    """Seconds per call of each function, one list entry per round.

    Every function is called once to warm up (compilation, caches); then each round calls every
    function ``reps`` times in turn (``reps`` a dict: per name, 1 for a name not in it; e.g. more
    calls of a fast baseline next to slow methods, so that its time is not one cold call), so that
    a change of machine load hits all methods alike.

    >>> times = interleaved_times({"sum": lambda: sum(range(100)), "max": lambda: max(range(100))}, rounds=3)
    >>> {name: len(seconds) for name, seconds in times.items()}   # one time per round (values vary)
    {'sum': 3, 'max': 3}
    """
    for f in fns.values():
        f()
    times: dict[str, list[float]] = {nm: [] for nm in fns}
    count = {nm: (reps.get(nm, 1) if isinstance(reps, dict) else reps) for nm in fns}
    for _ in range(rounds):
        for nm, f in fns.items():
            t0 = time.perf_counter()
            for _ in range(count[nm]):
                f()
            times[nm].append((time.perf_counter() - t0) / count[nm])
    return times


def speed_ratios(n: int = 10**6, rounds: int = 15, seed: int = 1) -> dict:
    """ns/value of each public function and of both baselines on 1e6 log-uniform k: the median and
    the fastest of interleaved rounds (the fastest is less sensitive to other processes on a
    shared machine); np.arcsin runs on min(k, 1/k) of the same k.

    The public functions run on this process's backend; the ``… (NumPy twin)`` entries call the
    generated pure-NumPy functions directly (the path of ``CONTENSOU_SYM_NO_NUMBA=1`` without the
    input check), so that both paths are timed in one run.

    >>> res = speed_ratios(n=1000, rounds=2)                       # ns/value: this machine's, this run's
    >>> sorted(res), res["n"], {"np.arcsin", "reference loop", "force"} <= set(res["median_ns"])
    (['fastest_ns', 'median_ns', 'n', 'rounds'], 1000, True)
    """
    import contensou_sym.numeric as cn
    from ..numeric import _friction_generated as g

    k = 10 ** np.random.default_rng(seed).uniform(-3, 3, n)
    fns = dict(bb.baseline_functions(n, np.minimum(k, 1 / k)))
    fns.update({"friction": lambda: cn.friction(k),
                "force": lambda: cn.force(k), "moment": lambda: cn.moment(k),
                "moment_about_ic": lambda: cn.moment_about_ic(k),
                "force_pade": lambda: cn.force_pade(k), "moment_pade": lambda: cn.moment_pade(k),
                "friction, uniform pressure": lambda: cn.friction(k, "uniform"),
                "force, uniform pressure": lambda: cn.force(k, "uniform")})
    if cn.backend() == "numba":
        fns.update({f"{nm} (NumPy twin)": (lambda nm=nm: getattr(g, f"{nm}_array")(k))
                    for nm in ("friction", "force", "moment")})
    times = interleaved_times(fns, rounds)
    return {"n": n, "rounds": rounds,
            "median_ns": {nm: float(np.median(v)) / n * 1e9 for nm, v in times.items()},
            "fastest_ns": {nm: float(np.min(v)) / n * 1e9 for nm, v in times.items()}}


def speed_table(res: dict, machine_line: bool = True) -> list[str]:
    """The result of :func:`speed_ratios` as Markdown: the machine, both baselines, and per function
    its ns/value and ratios to both baselines, median and fastest rounds.

    >>> res = {"n": 1000, "rounds": 5,                             # made-up figures, to show the layout
    ...        "median_ns": {"np.arcsin": 3.0, "reference loop": 10.0, "force": 30.0},
    ...        "fastest_ns": {"np.arcsin": 2.0, "reference loop": 8.0, "force": 24.0}}
    >>> for line in speed_table(res, machine_line=False)[2:]:
    ...     print(line)
    | function | ns/value | × np.arcsin | × ref. loop | fastest rounds: × np.arcsin | × ref. loop |
    |---|---|---|---|---|---|
    | force | 30 | 10 | 3 | 12 | 3 |
    """
    med, fast = res["median_ns"], res["fastest_ns"]
    lines = bb.speed_header(med, f"the same {res['n']} log-uniform k in [1e-3, 1e3] (np.arcsin on min(k, 1/k))",
                            f"median of {res['rounds']} interleaved rounds (fastest rounds: "
                            + ", ".join(f"{b} {fast[b]:.3g}" for b in bb.BASELINES if b in fast) + " ns/value)",
                            machine_line=machine_line)
    lines += ["", "| function | ns/value | × np.arcsin | × ref. loop | fastest rounds: × np.arcsin | × ref. loop |",
              "|---|---|---|---|---|---|"]
    lines += [f"| {nm} | {ns:.3g} | {bb.ratio_cells(ns, med)} | {bb.ratio_cells(fast[nm], fast)} |"
              for nm, ns in med.items() if nm not in bb.BASELINES]
    return lines


def startup_times() -> dict[str, float]:
    """Import time of contensou_sym.numeric and first-call time, in a fresh process."""
    import subprocess
    import sys

    code = ("import time; t=time.perf_counter(); import contensou_sym.numeric as cn; "
            "t1=time.perf_counter(); cn.friction(1.5); t2=time.perf_counter(); "
            "print(t1-t, t2-t1)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    imp, first = map(float, out.stdout.split())
    return {"import s": imp, "first call s (cached kernels)": first}


def charts(tables: dict[str, dict[str, dict]], out_dir: Path, base: dict[str, float] | None = None) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for name, tab in tables.items():
        for meth, r in tab.items():
            err = max(r["max"], 0.1) if np.isfinite(r["max"]) else 1e17
            ax.scatter(r["ns"], err, marker={"force": "o", "moment": "s", "moment_about_ic": "^"}[name])
            ax.annotate(meth if name == "force" else "", (r["ns"], err), fontsize=7)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ns = [r["ns"] for tab in tables.values() for r in tab.values()]
    ax.set_xlim(min(ns) / 2, max(ns) * 2)
    ax.set_ylim(0.05, 1e18)
    ax.axhline(3, color="k", lw=0.5, ls="--")
    ax.set_xlabel("cost, ns per value" + ("" if base is None else
                  f" ({bb.machine()['cpu']}; np.arcsin {base['np.arcsin']:.3g}, reference loop "
                  f"{base.get('reference loop', float('nan')):.3g} ns/value, same run)"))
    ax.set_ylabel("max error, ulp (inf plotted at 1e17)")
    ax.set_title("cost against error (o force, s moment, ^ moment about IC)")
    p = out_dir / "cost_vs_error.png"
    fig.tight_layout()
    fig.savefig(p, dpi=120)
    plt.close(fig)
    paths.append(p)
    for name, tab in tables.items():
        fig, ax = plt.subplots(figsize=(9, 5.5))
        for meth, r in tab.items():
            kk = r["k"]
            e = np.where(np.isfinite(r["err"]), np.maximum(r["err"], 1e-2), 1e17)
            m = np.isfinite(kk) & (kk > 0)
            ax.scatter(np.log10(kk[m]), e[m], s=2, label=meth)
        ax.set_yscale("log")
        ax.set_ylim(5e-3, 1e18)
        ax.axhline(3, color="k", lw=0.5, ls="--")
        ax.set_xlabel("log10 k")
        ax.set_ylabel("error, ulp (non-finite at 1e17)")
        ax.set_title(f"{name}: error against k per method")
        ax.legend(fontsize=7, markerscale=4)
        p = out_dir / f"error_vs_k_{name}.png"
        fig.tight_layout()
        fig.savefig(p, dpi=120)
        plt.close(fig)
        paths.append(p)
    return paths


def run(n_points: int = 100_000, rounds: int = 15, out_dir: str = "benchmarks/out",
        speed_n: int = 10**6, progress=print) -> dict:
    """The whole benchmark: accuracy table, ulps per decade, speed ratios, charts.

    >>> res = run(n_points=4000, rounds=5, speed_n=10**5)          # doctest: +SKIP
    >>> sorted(res)                                                # doctest: +SKIP
    ['baselines', 'per_decade', 'ratios', 'startup', 'tables']
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    ks = sample_points(n_points)
    progress(f"{len(ks)} points; reference: closed forms in mpmath with guard digits")
    tables = {name: accuracy_table(ks, name, progress) for name in QUANTITIES}
    base = table_baselines()
    lines = bb.speed_header(base, f"{TIMING_N} log-uniform k in [1e-3, 1e3] (np.arcsin on min(k, 1/k))",
                            "median of 5 rounds, as the fast methods below") + [
             "", f"{len(ks)} points (log-uniform over [1e-300, 1e300] and [1e-3, 1e3], dense on both sides of k = 1,"
             " subnormals, 0, inf, thresholds ± 4 ulp); reference: the closed forms in mpmath with guard digits;"
             f" ns/value on log-uniform k in [1e-3, 1e3] ({TIMING_N} values, median of 5 rounds; the slow methods"
             " on at most 200 of them, one round)", "",
             "| quantity | method | ns/value | × np.arcsin | × ref. loop | max ulp | mean ulp | where > 3 ulp |",
             "|---|---|---|---|---|---|---|---|"]
    for name, tab in tables.items():
        for meth, r in tab.items():
            lines.append(f"| {name} | {meth} | {r['ns']:.3g} | {bb.ratio_cells(r['ns'], base)} | {r['max']:.3g} "
                         f"| {r['mean']:.3g} | {r['where']} |")
    lines += ["", "ulps per decade of the generated code (max / mean / count):", "",
              "| decade | " + " | ".join(QUANTITIES) + " |", "|---" * (len(QUANTITIES) + 1) + "|"]
    gen_key = next(iter(tables["force"]))
    dec = {name: per_decade(tables[name][gen_key]["k"], tables[name][gen_key]["err"]) for name in QUANTITIES}
    for i, row in enumerate(dec["force"]):
        cells = [f"{d[i][1]:.2f} / {d[i][2]:.2f} / {d[i][3]}" for d in (dec[n] for n in QUANTITIES)]
        lines.append(f"| {row[0]} | " + " | ".join(cells) + " |")
    progress(f"speed: {speed_n} log-uniform k in [1e-3, 1e3], {rounds} interleaved rounds ...")
    ratios = speed_ratios(speed_n, rounds)
    start = startup_times()
    lines += ["", "## Speed of the public functions", ""] + speed_table(ratios, machine_line=False)
    lines += ["", "Start-up (fresh process):", ""] + [f"- {k_}: {v:.3g}" for k_, v in start.items()]
    text = "\n".join(lines)
    (out / "bench.md").write_text(text + "\n", encoding="utf-8")
    paths = charts(tables, out, base)
    progress(text)
    progress("charts: " + ", ".join(str(p) for p in paths) + f"  ({time.perf_counter() - t0:.0f} s)")
    return {"tables": tables, "baselines": base, "ratios": ratios, "startup": start, "per_decade": dec}


def main(args) -> int:
    """``contensou-sym bench``: the friction-law methods, then the ladder of rational laws."""
    quick = getattr(args, "quick", False)
    out_dir = getattr(args, "out", "benchmarks/out")
    if getattr(args, "speed_only", False):  # the speed ratios alone, on 1e6 k (this backend)
        import contensou_sym.numeric as cn

        rounds = getattr(args, "rounds", None) or (5 if quick else 15)
        print(f"backend {cn.backend()}")
        print("\n".join(speed_table(speed_ratios(10**5 if quick else 10**6, rounds))))
        return 0
    run(n_points=4000 if quick else 100_000, rounds=5 if quick else 15,
        out_dir=out_dir, speed_n=10**5 if quick else 10**6)
    script = Path(__file__).resolve().parents[3] / "benchmarks" / "bench_laws.py"
    if script.exists():  # a source checkout: the ladder's table and charts too
        import runpy
        import sys

        argv, sys.argv = sys.argv, [str(script), "--out", out_dir] + (["--quick"] if quick else [])
        try:
            runpy.run_path(str(script), run_name="__main__")
        except SystemExit as exc:
            if exc.code:
                return int(exc.code)
        finally:
            sys.argv = argv
    return 0
