"""Cost and error of the rational ladder, with the charts.

    .venv/bin/python benchmarks/bench_laws.py [--quick] [--out benchmarks/out]

* ns per value of every ladder law and of the exact law (numeric.force / numeric.moment) on the
  same log-uniform k in [1e-3, 1e3], in cache (8192 values, 200 calls a round: the arithmetic
  cost) and streaming (1e6 values: memory-bound), fastest of
  interleaved rounds, with the ratios to both baselines of ``contensou_sym.bench_baselines``
  (np.arcsin on the same array, the reference loop on as many values) measured in the same run;
* the split ladder (``split[y^d]``: the exact polynomial on k ≤ 1, a polynomial in
  y = sqrt(1 − 1/k²) on k > 1) likewise, and ``law(tol)`` for tol = 1e-4 … 1e-15: F and M
  together (``law.force_and_moment(k)``: one pass, y computed once, for a pair of split laws)
  as ratios to both baselines;
* ``laws.md``: the table law, degree, certified max rel. error F and M, ns per value;
* ``laws_fig2.png``: the paper's Fig. 2 (F and M, exact, with (1.4) and (1.6)) and beneath it the
  relative error |law/exact − 1| against k of (1.4), (1.6) and every ladder law;
* ``laws_cost_error.png``: the ladder and the split ladder on the cost–error plane (certified
  error vs ns/value), with the exact law and, for scale, the uniform-pressure law (another law,
  evaluated as exactly).

``numeric.law(tol)`` does not use these timings: it ranks by the operation count of
``numeric/cost.py`` (column "op count"), the same on every machine.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import contensou_sym.numeric as cn
from contensou_sym import bench_baselines as bb
from contensou_sym.bench import interleaved_times
from contensou_sym.numeric import laws


def timings(n: int, rounds: int, reps: int = 1, seed: int = 1) -> dict[str, float]:
    """ns per value of every law, both baselines and the exact law: the fastest of interleaved rounds
    (the minimum, not the median: the machine is shared and load only ever adds time), each round
    ``reps`` calls on the same ``n`` log-uniform k in [1e-3, 1e3] (np.arcsin on min(k, 1/k))."""
    kk = 10 ** np.random.default_rng(seed).uniform(-3, 3, n)
    fns = dict(bb.baseline_functions(n, np.minimum(kk, 1 / kk)))
    fns.update({"exact force": lambda: cn.force(kk), "exact moment": lambda: cn.moment(kk),
                "uniform force": lambda: cn.force(kk, "uniform"), "uniform moment": lambda: cn.moment(kk, "uniform")})
    fns.update({r.key: (lambda r=r: r(kk)) for r in laws._LADDER + laws._SPLIT})
    for tol in TOLS:
        chosen = laws.law(tol)
        fns[f"law({tol:g})"] = lambda c=chosen: c.force_and_moment(kk)
    times = interleaved_times(fns, rounds, reps)
    return {nm: float(np.min(v)) / n * 1e9 for nm, v in times.items()}


TOLS = (1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14, 1e-15)


def split_table(ns: dict[str, float]) -> str:
    """The split laws by degree, and law(tol) (F and M together)."""
    rows = ["| split law | max rel. error F | max rel. error M | ns/value F | ns/value M "
            "| × np.arcsin F | × ref. loop F | × np.arcsin M | × ref. loop M | op count (F, M) |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    by: dict = {}
    for r in laws._SPLIT:
        by.setdefault(r.n, {})[r.quantity] = r
    for d, pair in sorted(by.items()):
        F, M = pair.get("force"), pair.get("moment")
        cell = lambda r, what: "—" if r is None else what(r)  # noqa: E731
        rows.append(f"| split[y^{d}] | {cell(F, lambda r: f'{r.max_error:.2e}')} | {cell(M, lambda r: f'{r.max_error:.2e}')} "
                    f"| {cell(F, lambda r: f'{ns[r.key]:.2f}')} | {cell(M, lambda r: f'{ns[r.key]:.2f}')} "
                    f"| {_ratios(F, ns)} | {_ratios(M, ns)} "
                    f"| {cell(F, lambda r: str(r.cost))}, {cell(M, lambda r: str(r.cost))} |")
    rows += ["", "| law(tol) | chosen | max_error | op count F+M | ns/value F+M | × np.arcsin F+M | × ref. loop F+M |",
             "|---|---|---|---|---|---|---|"]
    for tol in TOLS:
        c = laws.law(tol)
        t = ns[f"law({tol:g})"]
        rows.append(f"| {tol:g} | {c.name} | {c.max_error:.2e} | {c.cost} | {t:.2f} | {bb.ratio_cells(t, ns, '.2f')} |")
    ex = ns["exact force"] + ns["exact moment"]
    rows.append(f"| (exact, separately) | force exact, moment exact | {laws.EXACT_MAX_REL:.0e} "
                f"| {laws.exact_cost('force') + laws.exact_cost('moment')} | {ex:.2f} | {bb.ratio_cells(ex, ns, '.2f')} |")
    return "\n".join(rows)


def _ratios(r, ns: dict[str, float]) -> str:
    """The two ratio cells of law ``r`` (None: two dashes)."""
    return "— | —" if r is None else bb.ratio_cells(ns[r.key], ns, ".2f")


def table(ns: dict[str, float]) -> str:
    rows = ["| law | degree F | degree M | max rel. error F | max rel. error M | ns/value F | ns/value M "
            "| × np.arcsin F | × ref. loop F | × np.arcsin M | × ref. loop M | op count (F, M) |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    by = {}
    for r in laws._LADDER:
        fam = r.key.split(":")[1]
        by.setdefault((fam, r.n), {})[r.quantity] = r
    for (fam, n), d in sorted(by.items(), key=lambda kv: (kv[0][1], kv[0][0] != "pade")):
        F, M = d.get("force"), d.get("moment")
        cell = lambda r, what: "—" if r is None else what(r)  # noqa: E731
        rows.append(f"| {fam} n={n} | {cell(F, lambda r: r.name)} | {cell(M, lambda r: r.name)} "
                    f"| {cell(F, lambda r: f'{r.max_error:.3e}')} | {cell(M, lambda r: f'{r.max_error:.3e}')} "
                    f"| {cell(F, lambda r: f'{ns[r.key]:.2f}')} | {cell(M, lambda r: f'{ns[r.key]:.2f}')} "
                    f"| {_ratios(F, ns)} | {_ratios(M, ns)} "
                    f"| {cell(F, lambda r: str(r.cost))}, {cell(M, lambda r: str(r.cost))} |")
    rows.append(f"| exact (numeric.force/moment) | (1.3) | (1.5) | {laws.EXACT_MAX_REL:.0e} | {laws.EXACT_MAX_REL:.0e} "
                f"| {ns['exact force']:.2f} | {ns['exact moment']:.2f} "
                f"| {bb.ratio_cells(ns['exact force'], ns, '.2f')} | {bb.ratio_cells(ns['exact moment'], ns, '.2f')} "
                f"| {laws.exact_cost('force')}, {laws.exact_cost('moment')} |")
    rows.append(f"| uniform pressure (numeric.force/moment, pressure=\"uniform\"; another law) | exact | exact "
                f"| {laws.EXACT_MAX_REL:.0e} | {laws.EXACT_MAX_REL:.0e} "
                f"| {ns['uniform force']:.2f} | {ns['uniform moment']:.2f} "
                f"| {bb.ratio_cells(ns['uniform force'], ns, '.2f')} | {bb.ratio_cells(ns['uniform moment'], ns, '.2f')} "
                f"| — |")
    return "\n".join(rows)


def _exact_mp(name: str, ks: np.ndarray) -> np.ndarray:
    from contensou_sym import pade

    return np.array([float(pade.exact_value(name, float(x), 30)) for x in ks])


def charts(out: Path, npts: int) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    # --- Fig. 2 with error curves beneath it
    kl = np.linspace(0, 4, 401)
    ke = np.logspace(-3, 3, npts)
    ex = {q: _exact_mp(q, ke) for q in ("force", "moment")}
    fig, (a1, a2, a3) = plt.subplots(3, 1, figsize=(7, 10), height_ratios=[1.2, 1, 1])
    a1.plot(kl, cn.force(kl), "k-", label="F/(Nf), exact (1.3)")
    a1.plot(kl, cn.force_pade(kl), "k--", label="(1.4)")
    a1.plot(kl, cn.moment(kl), "b-", label="M/(Nfε), exact (1.5)")
    a1.plot(kl, cn.moment_pade(kl), "b--", label="(1.6)")
    a1.set_xlabel("k = v/(ε|ω|)")
    a1.set_title("Fig. 2 of the paper: the exact law and the fractional-linear fits")
    a1.legend(fontsize=8)
    for ax, q in ((a2, "force"), (a3, "moment")):
        for r in laws.ladder(q):
            err = np.abs(r(ke) / ex[q] - 1)
            fam = r.key.split(":")[1]
            style = "--" if fam == "pade" else "-"
            lw = 2.5 if r.n == 1 and fam == "pade" else 1
            lab = r.name + (" = (1.4)" if q == "force" and r.n == 1 and fam == "pade" else "")
            lab += " = (1.6)" if q == "moment" and r.n == 1 and fam == "pade" else ""
            col = "k" if (r.n == 1 and fam == "pade") else plt.cm.viridis((r.n - 1) / 7)
            ax.loglog(ke, np.maximum(err, 1e-17), style, lw=lw, label=lab, color=col)
        ax.set_ylim(1e-9, 1)
        ax.axvline(1, color="0.7", lw=0.5)
        ax.set_ylabel(f"|{'F' if q == 'force' else 'M'}_law/{'F' if q == 'force' else 'M'} − 1|")
        ax.set_xlabel("k")
        ax.legend(fontsize=6, ncol=3)
    fig.tight_layout()
    p = out / "laws_fig2.png"
    fig.savefig(p, dpi=130)
    plt.close(fig)
    paths.append(p)
    return paths


def cost_chart(out: Path, ns: dict[str, float]) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    for q, mk in (("force", "o"), ("moment", "s")):
        for fam, col in (("pade", "tab:orange"), ("minimax", "tab:blue")):
            rs = [r for r in laws.ladder(q) if r.key.split(":")[1] == fam]
            ax.loglog([ns[r.key] for r in rs], [r.max_error for r in rs], mk, color=col,
                        label=f"{q} {fam}", mfc="none" if q == "moment" else col)
            for r in rs:
                ax.annotate(r.name.split("[")[1][:-1], (ns[r.key], r.max_error), fontsize=6)
        rs = laws.split_ladder(q)
        ax.loglog([ns[r.key] for r in rs], [max(r.max_error, 1e-18) for r in rs], mk + "-", color="tab:green",
                  label=f"{q} split[y^d]", mfc="none" if q == "moment" else "tab:green", lw=0.8)
        for r in rs[::3]:
            ax.annotate(str(r.n), (ns[r.key], max(r.max_error, 1e-18)), fontsize=6)
        ax.loglog([ns[f"exact {q}"]], [laws.EXACT_MAX_REL], mk, color="k", label=f"{q} exact (numeric.{q})")
        ax.loglog([ns[f"uniform {q}"]], [laws.EXACT_MAX_REL], mk, color="tab:red", mfc="none",
                  label=f"{q}, uniform pressure (another law: exact, ≤ 3 ulp)")
    ax.set_xlabel(f"ns per value, in cache (float64, {cn.backend()}, {bb.machine()['cpu']}; np.arcsin "
                  f"{ns['np.arcsin']:.1f} ns, reference loop {ns.get('reference loop', float('nan')):.1f} ns)")
    ax.axhline(2.0**-53, color="0.6", lw=0.5, ls=":")
    ax.axvline(ns["np.arcsin"], color="0.6", lw=0.5, ls=":")
    ax.set_ylabel("certified max relative (approximation) error on [0, ∞)")
    ax.set_title("The rational ladder and the split ladder: cost against error")
    ax.legend(fontsize=7)
    fig.tight_layout()
    p = out / "laws_cost_error.png"
    fig.savefig(p, dpi=130)
    plt.close(fig)
    return p


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="benchmarks/out")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    # in cache (8192 values, 64 kB): the arithmetic cost, what law(tol) ranks by; streaming
    # (1e6 values): memory-bound, all rational laws cost about the same
    r_cache, r_big = (5, 20) if args.quick else (25, 200), (3 if args.quick else 20)
    e_big = 5 if args.quick else 6
    n_big = 10**e_big
    ns = timings(8192, r_cache[0], reps=r_cache[1])
    big = timings(n_big, r_big)
    cmd = "python benchmarks/bench_laws.py" + (" --quick" if args.quick else "")
    head = lambda t, on, st, first: "\n".join(bb.speed_header(t, on, st, machine_line=first))  # noqa: E731
    text = f"`{cmd}`; backend {cn.backend()}; ns/value on log-uniform k in [1e-3, 1e3].\n\n"
    text += head(ns, "the same 8192 values per call (np.arcsin on min(k, 1/k))",
                 f"fastest of {r_cache[0]} interleaved rounds of {r_cache[1]} calls", True)
    text += "\n\nin cache (8192 values per call):\n\n" + table(ns)
    text += "\n\nsplit ladder and law(tol), in cache:\n\n" + split_table(ns)
    text += "\n\n" + head(big, f"the same {n_big} values per call (np.arcsin on min(k, 1/k))",
                          f"fastest of {r_big} interleaved rounds", False)
    text += f"\n\nstreaming (1e{e_big} values per call, memory-bound):\n\n" + table(big)
    text += f"\n\nsplit ladder and law(tol), streaming (1e{e_big} values per call):\n\n" + split_table(big)
    (out / "laws.md").write_text(text + "\n", encoding="utf-8")
    print(text)
    paths = charts(out, 150 if args.quick else 600) + [cost_chart(out, ns)]
    print("charts:", ", ".join(map(str, paths)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
