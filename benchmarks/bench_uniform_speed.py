"""Cost of the uniform-pressure kernels against the exact Hertz kernels, and both baselines of
``contensou_sym.bench_baselines`` (np.arcsin, the reference loop), all timed in the same run.

    .venv/bin/python benchmarks/bench_uniform_speed.py [--rounds 7] [--out benchmarks/out]
    CONTENSOU_SYM_NO_NUMBA=1 .venv/bin/python benchmarks/bench_uniform_speed.py   # the NumPy twins

On 8192 k (in cache; 200 calls a round, best of ``--rounds``) drawn uniformly in [0.85, 1.2] (the
k = 1 neighbourhood, where the old double-double AGM cost µs per value) and log-uniform in
[1e-3, 1e3] (the benchmark's mix), and on 1e6 log-uniform k (3 calls a round): ``force``,
``moment``, ``moment_about_ic`` and ``friction`` of each pressure, with ``out=`` buffers (no page
faults), and ``friction`` without them (two new arrays a call: on 1e6 values the page faults of
fresh memory show).  Writes ``<out>/bench_uniform_speed.md``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import contensou_sym.numeric as cn
from contensou_sym import bench_baselines as bb

FUNCTIONS = ("force", "moment", "moment_about_ic", "friction", "friction, new arrays (no out=)")


def _caller(fname: str, pressure: str, k: np.ndarray):
    outs = (np.empty_like(k), np.empty_like(k))
    f = getattr(cn, fname.split(",")[0])
    if fname.startswith("friction, new"):
        return lambda: f(k, pressure)
    if fname == "friction":
        return lambda: f(k, pressure, out=outs)
    return lambda: f(k, pressure, out=outs[0])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--rounds", type=int, default=7)
    p.add_argument("--out", default="benchmarks/out")
    args = p.parse_args()
    rng = np.random.default_rng(4)
    n = 8192
    inputs = {"k uniform in [0.85, 1.2], 8192 values": (rng.uniform(0.85, 1.2, n), 200),
              "k log-uniform in [1e-3, 1e3], 8192 values": (10 ** rng.uniform(-3, 3, n), 200),
              "k log-uniform in [1e-3, 1e3], 1e6 values": (10 ** rng.uniform(-3, 3, 10**6), 3)}
    base_fns = bb.baseline_functions(n)
    for f in base_fns.values():
        f()
    lines = []
    for title, (k, calls) in inputs.items():
        callers = {(fn, pr): _caller(fn, pr, k) for fn in FUNCTIONS for pr in ("hertz", "uniform")}
        for c in callers.values():
            c()
        best = {key: float("inf") for key in callers}
        base = {b: float("inf") for b in base_fns}
        for _ in range(args.rounds):   # interleaved: every method and baseline once a round
            for b, f in base_fns.items():
                base[b] = min(base[b], bb.fastest_ns(f, n, 1, 200))
            for key, c in callers.items():
                best[key] = min(best[key], bb.fastest_ns(c, k.size, 1, calls))
        lines += [f"### {title}", ""]
        lines += bb.speed_header(base, f"{n} values (np.arcsin on uniform x in [-1, 1])",
                                 f"best of {args.rounds} interleaved rounds", machine_line=not lines)
        lines += ["", "| function | hertz ns/value | uniform ns/value | uniform / hertz | uniform × np.arcsin | "
                  "uniform × ref. loop |", "|---|---|---|---|---|---|"]
        for fn in FUNCTIONS:
            h, u = best[fn, "hertz"], best[fn, "uniform"]
            lines.append(f"| {fn} | {h:.3g} | {u:.3g} | {u / h:.2f} | {bb.ratio_cells(u, base)} |")
        lines.append("")
    text = (f"Backend: {cn.backend()}.  Command: `.venv/bin/python benchmarks/bench_uniform_speed.py "
            f"--rounds {args.rounds}`.\n\n" + "\n".join(lines) + "\n")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench_uniform_speed.md").write_text(text, encoding="utf-8")
    print(text)


if __name__ == "__main__":
    main()
