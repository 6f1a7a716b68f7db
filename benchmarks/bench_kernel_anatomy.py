"""Where the exact laws' time goes: the fused kernels ``friction_loop`` (Hertz and uniform
pressure) on k drawn inside one piece at a time, the Hertz loop compiled as it is and with
``fastmath={"contract"}``, and the cost of one NumPy array pass; all as ratios to the two
baselines of ``contensou_sym.bench_baselines`` (np.arcsin, the reference loop) in the same run.

    .venv/bin/python benchmarks/bench_kernel_anatomy.py [--rounds 7]

* ``friction_loop`` of ``numeric/_friction_generated.py`` and of ``numeric/_uniform_generated.py``
  on 8192 k in [1e-3, 1], (1, 2], (2, 1e3] and log-uniform in [1e-3, 1e3] (the benchmark's mix);
* the Hertz loop recompiled with ``fastmath={"contract"}`` (LLVM fuses a·b + c into one fma; this
  changes roundings and breaks the compensated k <= 1 moment, so it is an experiment, not the
  package's code);
* NumPy: one multiply of two 8192-arrays, one add of a scalar, and on 1e6 values the index
  list (``flatnonzero``), the gather and the scatter of the NumPy twins.

Best of ``--rounds`` rounds of 300 calls (8192 values) or 3 calls (1e6 values).
"""

from __future__ import annotations

import argparse

import numpy as np

import contensou_sym.numeric as cn
from contensou_sym import bench_baselines as bb
from contensou_sym.numeric import _friction_generated as gen
from contensou_sym.numeric import _uniform_generated as ugen


def best(fn, calls: int, n: int, rounds: int) -> float:
    """ns per value: the fastest of ``rounds`` rounds of ``calls`` calls on ``n`` values."""
    return bb.fastest_ns(fn, n, rounds, calls)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--rounds", type=int, default=7)
    rounds = p.parse_args().rounds
    if cn.backend() != "numba":
        raise SystemExit("this benchmark needs numba (unset CONTENSOU_SYM_NO_NUMBA)")
    import numba

    plain = numba.njit(error_model="numpy")(gen.friction_loop.py_func)
    fused = numba.njit(error_model="numpy", fastmath={"contract"})(gen.friction_loop.py_func)

    rng = np.random.default_rng(1)
    n = 8192
    mix = 10 ** rng.uniform(-3, 3, n)
    x = np.minimum(mix, 1 / mix)
    o0, o1, ox = np.empty(n), np.empty(n), np.empty(n)
    ranges = {f"k in {lo}..{hi}": rng.uniform(a, b, n)
              for lo, hi, a, b in (("1e-3", "1", 1e-3, 1.0), ("1", "2", np.nextafter(1.0, 2.0), 2.0),
                                   ("2", "1e3", np.nextafter(2.0, 3.0), 1e3))}
    ranges["log-uniform [1e-3, 1e3]"] = mix
    for ks in ranges.values():
        gen.friction_loop(ks, o0, o1)
        ugen.friction_loop(ks, o0, o1)
    plain(mix, o0, o1)
    fused(mix, o0, o1)
    a = b = 1 + rng.random(n)
    rows = {"np.arcsin (8192)": best(lambda: np.arcsin(x, out=ox), 300, n, rounds)}
    t_ref = bb.reference_input(n)
    bb.reference_loop(t_ref)
    rows["reference loop (8192)"] = best(lambda: bb.reference_loop(t_ref), 300, n, rounds)
    for name, ks in ranges.items():
        rows[f"Hertz friction_loop, {name}"] = best(lambda ks=ks: gen.friction_loop(ks, o0, o1), 300, n, rounds)
    for name, ks in ranges.items():
        rows[f"uniform friction_loop, {name}"] = best(lambda ks=ks: ugen.friction_loop(ks, o0, o1), 300, n, rounds)
    rows["Hertz loop recompiled, no contraction"] = best(lambda: plain(mix, o0, o1), 300, n, rounds)
    rows["Hertz loop recompiled, contracted to fma"] = best(lambda: fused(mix, o0, o1), 300, n, rounds)
    rows["NumPy a*b (8192)"] = best(lambda: a * b, 300, n, rounds)
    rows["NumPy a + 1.5 (8192)"] = best(lambda: a + 1.5, 300, n, rounds)
    base = {"np.arcsin": rows["np.arcsin (8192)"], "reference loop": rows["reference loop (8192)"]}
    print("\n".join(bb.speed_header(base, "8192 values (np.arcsin on min(k, 1/k), into a given array)",
                                    f"fastest of {rounds} rounds of 300 calls")))
    print(f"\n| 8192 values | ns/value | {' | '.join(bb.RATIO_COLUMNS)} |\n|---|---|---|---|")
    for name, ns in rows.items():
        print(f"| {name} | {ns:.2f} | {bb.ratio_cells(ns, base, '.2f')} |")

    big = 10 ** rng.uniform(-3, 3, 10**6)
    xb = np.minimum(big, 1 / big)
    idx = np.flatnonzero(big <= 1)
    vals = big[idx]
    out = np.empty_like(big)

    def scatter():
        out[idx] = vals

    t_big = bb.reference_input(big.size)
    big_rows = {"np.arcsin (1e6)": best(lambda: np.arcsin(xb), 3, big.size, rounds),
                "reference loop (1e6)": best(lambda: bb.reference_loop(t_big), 3, big.size, rounds),
                "flatnonzero(k <= 1), per input": best(lambda: np.flatnonzero(big <= 1), 3, big.size, rounds),
                "gather k[idx], per element": best(lambda: big[idx], 3, idx.size, rounds),
                "scatter out[idx] = v, per element": best(scatter, 3, idx.size, rounds)}
    base = {"np.arcsin": big_rows["np.arcsin (1e6)"], "reference loop": big_rows["reference loop (1e6)"]}
    print()
    print("\n".join(bb.speed_header(base, "1e6 values (np.arcsin on min(k, 1/k))",
                                    f"fastest of {rounds} rounds of 3 calls", machine_line=False)))
    print(f"\n| 1e6 values | ns (per input or element) | {' | '.join(bb.RATIO_COLUMNS)} |\n|---|---|---|---|")
    for name, ns in big_rows.items():
        print(f"| {name} | {ns:.2f} | {bb.ratio_cells(ns, base, '.2f')} |")


if __name__ == "__main__":
    main()
