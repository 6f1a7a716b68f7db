"""Benchmark: the import time of ``contensou_sym.numeric`` as a ratio to ``import numpy``.

Run on demand (never in the unit tests):

    PYTHONPATH=src .venv/bin/python benchmarks/bench_import.py [--runs 20] [--src DIR ...]

Each run is a fresh interpreter that times one ``import`` with ``time.perf_counter`` (interpreter
start-up excluded); the runs of the two imports alternate, so that a change of machine load hits
both alike, and the medians are compared.  The package's run also times its first kernel call
(``friction(1.5)``, which imports numba and loads the compiled kernels from numba's cache) and
lists which of numba, sympy, mpmath, scipy the import put in ``sys.modules``.

``--src`` times the package from other source trees as well (e.g. an export of an older commit:
``git archive <commit> src | tar -x -C /tmp/old``, then ``--src /tmp/old/src``).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

import numpy as np

from contensou_sym.bench_baselines import describe_machine

_NUMPY = "import time; t = time.perf_counter(); import numpy; print(time.perf_counter() - t)"
_PACKAGE = (
    "import json, sys, time; t = time.perf_counter(); import contensou_sym.numeric as cn; "
    "t1 = time.perf_counter(); mods = [m for m in ('numba', 'sympy', 'mpmath', 'scipy') "
    "if m in sys.modules]; t1b = time.perf_counter(); cn.friction(1.5); t2 = time.perf_counter(); "
    "print(json.dumps([t1 - t, t2 - t1b, mods]))")


def _run(code: str, src: str | None) -> str:
    env = dict(os.environ)
    if src is not None:
        env["PYTHONPATH"] = src
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                         check=True)
    return out.stdout.strip()


def measure(runs: int, srcs: list[str | None]) -> dict:
    """Median import times (s) over ``runs`` fresh interpreters each, interleaved."""
    for src in srcs:  # warm the byte-code and numba caches
        _run(_PACKAGE, src)
    numpy_t: list[float] = []
    pkg: dict[str | None, list] = {s: [] for s in srcs}
    for _ in range(runs):
        numpy_t.append(float(_run(_NUMPY, None)))
        for src in srcs:
            pkg[src].append(json.loads(_run(_PACKAGE, src)))
    base = float(np.median(numpy_t))
    rows = {}
    for src, res in pkg.items():
        imp = float(np.median([r[0] for r in res]))
        rows[src or "PYTHONPATH"] = {
            "import s": imp, "ratio to import numpy": imp / base,
            "first call s": float(np.median([r[1] for r in res])),
            "modules after import": res[-1][2]}
    return {"import numpy s": base, "runs": runs, "package": rows}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=20, help="fresh interpreters per import (default 20)")
    ap.add_argument("--src", action="append", default=[], help="another source tree to time")
    args = ap.parse_args(argv)
    res = measure(args.runs, [None, *args.src])
    print(f"Machine: {describe_machine()}.  Times from this machine and this run; the baseline of an "
          "import time is `import numpy` (the speed baselines of bench_baselines do not apply to it).")
    print(f"import numpy: {res['import numpy s'] * 1e3:.1f} ms (median of {args.runs} fresh interpreters)")
    for name, row in res["package"].items():
        print(f"import contensou_sym.numeric [{name}]: {row['import s'] * 1e3:.1f} ms = "
              f"{row['ratio to import numpy']:.2f}x import numpy; first friction call "
              f"{row['first call s'] * 1e3:.0f} ms; imported: {', '.join(row['modules after import']) or 'none'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
