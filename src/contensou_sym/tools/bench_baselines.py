"""The two speed baselines of every benchmark table, and the machine the table was measured on.

A benchmark gives each method's time as a ratio to baselines timed in the same run on arrays of
the same size, with the same statistic (median or fastest of interleaved rounds):

* ``np.arcsin`` on an array of the batch's size.  Its cost is NumPy's: a SIMD kernel where NumPy
  has one for the CPU (about 3 ns/value with AVX-512), libm's scalar ``asin`` elsewhere (about
  25 ns/value on an AVX2-only CPU), so ratios to it move by ~8x between machines;
* :func:`reference_loop`: fixed arithmetic, one square root and two Horner sums of degree 16 per
  value, compiled by numba without fast-math (no fma contraction, no reassociation).  It calls no
  libm function (the square root is the IEEE-754 instruction), so its cost is set by the CPU's
  correctly rounded double-precision ``*``, ``+`` and ``sqrt`` (their latency along the two Horner
  chains and their throughput, with as many SIMD lanes as LLVM vectorises the loop to on that
  CPU), and its results are the same on every IEEE-754 machine.

:func:`machine` names the machine (CPU model, logical CPUs, NumPy's runtime SIMD report,
numpy/numba versions); :func:`speed_header` writes it with both baselines' ns/value at the top of
a table, and :func:`ratio_cells` writes a method's ratio to both.
"""

from __future__ import annotations

import math
import os
import platform
import sys
from functools import lru_cache
from importlib import metadata
from typing import Callable

import numpy as np

__all__ = ["P_COEFFS", "Q_COEFFS", "DEGREE", "BASELINES", "reference_loop", "reference_input",
           "baseline_functions", "fastest_ns", "time_baselines", "numpy_simd", "machine", "describe_machine", "machine_sentence", "speed_header",
           "ratios", "ratio_cells", "RATIO_COLUMNS", "metadata_record"]

DEGREE = 16
#: p(t) = Σ_{j=0}^{16} 2^-j t^j  (a geometric sum, (1 − (t/2)^17)/(1 − t/2)); exact in float64
P_COEFFS: tuple[float, ...] = tuple(math.ldexp(1.0, -j) for j in range(DEGREE + 1))
#: q(s) = Σ_{j=0}^{16} (−1)^j 2^-j s^j  (= (1 + (s/2)^17)/(1 + s/2), 17 being odd); exact in float64
Q_COEFFS: tuple[float, ...] = tuple((-1.0) ** j * math.ldexp(1.0, -j) for j in range(DEGREE + 1))

BASELINES = ("np.arcsin", "reference loop")
#: column headings for :func:`ratio_cells`
RATIO_COLUMNS = ("× np.arcsin", "× ref. loop")


def _reference_loop_py(t, out):
    """out[i] = p(t[i]) + q(sqrt(t[i])), each Horner step one multiply then one add, in this order."""
    for i in range(t.shape[0]):
        x = t[i]
        s = np.sqrt(x)
        p = _P[DEGREE]
        for j in range(DEGREE - 1, -1, -1):
            p = p * x + _P[j]
        q = _Q[DEGREE]
        for j in range(DEGREE - 1, -1, -1):
            q = q * s + _Q[j]
        out[i] = p + q


_P = np.array(P_COEFFS)
_Q = np.array(Q_COEFFS)


@lru_cache(maxsize=None)
def _compiled() -> Callable | None:
    """The loop compiled by numba with IEEE semantics (fastmath off: no fma contraction), or None
    without numba.  Independent of ``CONTENSOU_SYM_NO_NUMBA``: the baseline measures the machine,
    not the package's backend."""
    try:
        import numba
    except ImportError:
        return None
    return numba.njit(fastmath=False, error_model="numpy", nogil=True)(_reference_loop_py)


def reference_loop(t: np.ndarray) -> np.ndarray:
    """The reference loop: for each float64 t ≥ 0 of ``t``, with s = fl(√t),

        p(t) + q(s),  p(t) = Σ_{j=0}^{16} 2^-j t^j,  q(s) = Σ_{j=0}^{16} (−1)^j 2^-j s^j,

    both by Horner (``acc = acc * x + c_j`` from j = 15 down to 0, starting from c_16), every
    ``*``, ``+`` and the square root rounded once to nearest (no fma, no reassociation), so the
    result is the same float64 on every IEEE-754 machine; a new array like a ufunc.  On t ∈ [0, 1]
    all terms are normal and the sums well-conditioned (p's terms are positive, q's alternate with
    ratio ≤ 1/2), so the result is within a few ulp of the exact value of the formula at fl(√t).
    Per value: 1 sqrt, 32 multiplies, 33 adds, one load and one store.  Needs numba (RuntimeError
    without it).

    >>> reference_loop(np.array([0.0, 1.0])).tolist()             # p(0) + q(0); p(1) + q(1), exactly
    [2.0, 2.666656494140625]
    """
    fn = _compiled()
    if fn is None:
        raise RuntimeError("the reference loop needs numba (pip install numba)")
    t = np.ascontiguousarray(t, dtype=np.float64)
    out = np.empty_like(t)
    fn(t, out)
    return out


def reference_input(n: int) -> np.ndarray:
    """The reference loop's timing input: t_i = (i + 1/2)/n, i < n, a fixed grid on (0, 1).

    >>> reference_input(4)
    array([0.125, 0.375, 0.625, 0.875])
    """
    return (np.arange(n, dtype=np.float64) + 0.5) / n


def baseline_functions(n: int, arcsin_input: np.ndarray | None = None) -> dict[str, Callable[[], object]]:
    """The baselines as functions of no argument on n values, to time with the methods.

    ``np.arcsin`` on ``arcsin_input`` (an array of size n, the script's own; default n values
    uniform in [−1, 1], seed 0), the reference loop on :func:`reference_input` (n); the loop is
    left out without numba (its ratios then read "n/a").

    >>> sorted(baseline_functions(8))
    ['np.arcsin', 'reference loop']
    >>> baseline_functions(8, np.zeros(3))
    Traceback (most recent call last):
        ...
    ValueError: arcsin_input must have n = 8 values, not 3
    """
    x = np.random.default_rng(0).uniform(-1, 1, n) if arcsin_input is None else np.asarray(arcsin_input)
    if x.size != n:
        raise ValueError(f"arcsin_input must have n = {n} values, not {x.size}")
    out: dict[str, Callable[[], object]] = {"np.arcsin": lambda: np.arcsin(x)}
    if _compiled() is not None:
        t = reference_input(n)
        out["reference loop"] = lambda: reference_loop(t)
    return out


def fastest_ns(fn: Callable[[], object], n: int, rounds: int, calls: int) -> float:
    """ns per value of ``fn`` (a call on n values): the fastest of ``rounds`` rounds of ``calls`` calls.

    >>> fastest_ns(lambda: np.arcsin(np.zeros(64)), 64, rounds=3, calls=10) > 0     # ns/value (varies)
    True
    """
    import time

    best = math.inf
    for _ in range(rounds):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - t0) / calls)
    return best / n * 1e9


def time_baselines(n: int = 8192, rounds: int = 5, calls: int = 20) -> dict[str, float]:
    """ns/value of each baseline of :func:`baseline_functions` (n), on its own: the fastest of
    ``rounds`` rounds of ``calls`` calls, after one warm-up call (for a script that cannot
    interleave the baselines with its methods, or interleaves by calling this once a round).

    >>> sorted(time_baselines(n=64, rounds=2, calls=2))
    ['np.arcsin', 'reference loop']
    """
    out = {}
    for nm, f in baseline_functions(n).items():
        f()
        out[nm] = fastest_ns(f, n, rounds, calls)
    return out


# ------------------------------------------------------------------ the machine -----------------

def _numpy_cpu_tables():
    """NumPy's runtime CPU tables (baseline, dispatch targets, features), or None if absent."""
    for mod in ("numpy._core._multiarray_umath", "numpy.core._multiarray_umath"):  # numpy ≥ 2, 1.x
        try:
            m = __import__(mod, fromlist=["__cpu_features__"])
            return (list(m.__cpu_baseline__), list(m.__cpu_dispatch__), dict(m.__cpu_features__))
        except (ImportError, AttributeError):
            continue
    return None


def numpy_simd() -> dict:
    """NumPy's SIMD report at runtime, as ``numpy.show_runtime()`` gives it (numpy ≥ 1.24): the
    compiled-in baseline, the dispatch targets this CPU has (``found``) and lacks, and whether any
    AVX-512 target is available (None where NumPy does not say).

    >>> sorted(numpy_simd())
    ['avx512', 'baseline', 'found', 'not_found']
    """
    tables = _numpy_cpu_tables()
    if tables is None:
        return {"baseline": [], "found": [], "not_found": [], "avx512": None}
    baseline, dispatch, features = tables
    found = [f for f in dispatch if features.get(f)]
    avx = [v for f, v in features.items() if f.startswith("AVX512") or f == "X86_V4"]
    return {"baseline": baseline, "found": found, "not_found": [f for f in dispatch if f not in found],
            "avx512": any(avx) if avx else None}


def _cpu_model() -> tuple[str, bool]:
    """The CPU model (``/proc/cpuinfo`` where there is one, else ``platform``) and whether the
    kernel reports a hypervisor."""
    model, virtual = "", False
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as fh:
            for line in fh:
                key, _, val = line.partition(":")
                key = key.strip().lower()
                if not model and key in ("model name", "hardware", "cpu model", "processor") and \
                        not val.strip().isdigit():
                    model = val.strip()
                if key == "flags" and "hypervisor" in val.split():
                    virtual = True
    except OSError:
        pass
    return model or platform.processor() or platform.machine() or "unknown CPU", virtual


def _version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def machine() -> dict:
    """The machine and software a timing ran on: CPU model, logical CPUs (and those this process
    may use), the 1-minute load average now (other processes on a shared machine), OS and
    architecture, NumPy's runtime SIMD report, Python/numpy/numba versions, the package's numeric
    backend.

    >>> m = machine()
    >>> sorted(m)[:4], m["numpy"] == np.__version__
    (['backend', 'cpu', 'load_average_1min', 'logical_cpus'], True)
    """
    model, virtual = _cpu_model()
    try:
        usable = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        usable = os.cpu_count()
    try:
        from ..numeric import backend
        be = backend()
    except ImportError:
        be = None
    try:
        load = round(os.getloadavg()[0], 2)
    except (AttributeError, OSError):
        load = None
    return {"cpu": model, "virtual_machine": virtual, "logical_cpus": os.cpu_count(),
            "usable_cpus": usable, "load_average_1min": load, "system": f"{platform.system()} {platform.machine()}",
            "numpy_simd": numpy_simd(), "python": platform.python_version(),
            "numpy": np.__version__, "numba": _version("numba"), "backend": be}


def describe_machine(m: dict | None = None) -> str:
    """One line naming the machine of :func:`machine`.

    >>> m = {"cpu": "Example CPU 3000", "virtual_machine": False, "logical_cpus": 2, "usable_cpus": 2,
    ...      "load_average_1min": None, "system": "Linux x86_64", "python": "3.11.7", "numpy": "2.0.0",
    ...      "numba": "0.60.0", "backend": "numba",
    ...      "numpy_simd": {"baseline": ["SSE", "SSE2"], "found": ["AVX2"], "not_found": ["AVX512F"], "avx512": False}}
    >>> print(describe_machine(m))
    Example CPU 3000, 2 logical CPUs, Linux x86_64; NumPy runtime SIMD: baseline SSE SSE2, dispatch found AVX2, not found AVX512F; AVX-512: no; Python 3.11.7, numpy 2.0.0, numba 0.60.0, backend numba
    """
    m = machine() if m is None else m
    simd = m["numpy_simd"]
    avx = {True: "AVX-512: yes", False: "AVX-512: no", None: "AVX-512: not reported"}[simd["avx512"]]
    cpus = f"{m['logical_cpus']} logical CPUs" + (f" ({m['usable_cpus']} usable)"
                                                 if m["usable_cpus"] != m["logical_cpus"] else "")
    if m.get("load_average_1min") is not None:
        cpus += f" (1-minute load average {m['load_average_1min']:g} when written)"
    simd_txt = (f"baseline {' '.join(simd['baseline']) or '?'}, dispatch found {' '.join(simd['found']) or 'none'}"
                f", not found {' '.join(simd['not_found']) or 'none'}; {avx}") if simd["baseline"] or simd["found"] \
        else "not reported by this NumPy"
    return (f"{m['cpu']}{' (virtual machine)' if m['virtual_machine'] else ''}, {cpus}, {m['system']}; "
            f"NumPy runtime SIMD: {simd_txt}; Python {m['python']}, numpy {m['numpy']}, "
            f"numba {m['numba'] or 'not installed'}, backend {m['backend']}")


def machine_sentence(m: dict | None = None) -> str:
    """"Machine: …" (:func:`describe_machine`), and that the speed figures are this machine's.

    >>> machine_sentence().startswith("Machine: ")
    True
    """
    return f"Machine: {describe_machine(m)}.  Every speed figure is from this machine and this run."


def speed_header(base_ns: dict[str, float], on: str, statistic: str, m: dict | None = None,
                 machine_line: bool = True, per: str = "value") -> list[str]:
    """Markdown lines for the top of a speed table: the machine (unless ``machine_line`` is False,
    for a second table under the same header), and both baselines' ns/value (``base_ns``: ns/value
    by name of :data:`BASELINES`), timed on ``on`` (e.g. "8192 values") with ``statistic``; the
    table's ratios are time per ``per`` (a value, a step, a τ*) over the baseline's time per value.

    >>> print(speed_header({"np.arcsin": 3.0, "reference loop": 10.0}, "8192 values", "median of 5 rounds",
    ...                    machine_line=False)[0])
    Baselines, timed in the same run on 8192 values, median of 5 rounds: np.arcsin 3 ns/value; reference loop (`bench_baselines.reference_loop`: 1 sqrt + 2 Horner sums of degree 16 per value, numba, no fma) 10 ns/value.  "× np.arcsin", "× ref. loop": time per value / the baseline's time per value.
    """
    loop = base_ns.get("reference loop", math.nan)
    head = [machine_sentence(m), ""] if machine_line else []
    return head + [
        f"Baselines, timed in the same run on {on}, {statistic}: np.arcsin "
        f"{base_ns['np.arcsin']:.3g} ns/value; reference loop (`bench_baselines.reference_loop`: "
        "1 sqrt + 2 Horner sums of degree 16 per value, numba, no fma) "
        + (f"{loop:.3g} ns/value" if math.isfinite(loop) else "n/a (numba not installed)")
        + f".  \"× np.arcsin\", \"× ref. loop\": time per {per} / the baseline's time per value."]


def ratios(ns: float, base_ns: dict[str, float]) -> tuple[float, float]:
    """(ns / np.arcsin's ns, ns / the reference loop's ns); nan for a baseline not timed.

    >>> ratios(30.0, {"np.arcsin": 3.0, "reference loop": 10.0})
    (10.0, 3.0)
    """
    return tuple(ns / base_ns[b] if b in base_ns and base_ns[b] > 0 else math.nan for b in BASELINES)


def ratio_cells(ns: float, base_ns: dict[str, float], fmt: str = ".3g") -> str:
    """``"a | b"``: the two ratios of :func:`ratios` as Markdown cells ("n/a" for nan).

    >>> ratio_cells(30.0, {"np.arcsin": 3.0})                      # the reference loop not timed
    '10 | n/a'
    """
    return " | ".join("n/a" if not math.isfinite(r) else format(r, fmt) for r in ratios(ns, base_ns))


def metadata_record(base_ns: dict[str, float], n: int, statistic: str) -> dict:
    """The machine and the baselines, for a JSON output.

    >>> sorted(metadata_record({"np.arcsin": 3.0}, 8192, "median of 5 rounds"))
    ['baseline_values', 'baselines_ns_per_value', 'command_line', 'machine', 'reference_loop', 'statistic']
    """
    return {"machine": machine(), "baselines_ns_per_value": {b: base_ns.get(b) for b in BASELINES},
            "baseline_values": n, "statistic": statistic,
            "reference_loop": "per value t: p(t) + q(sqrt t), p = sum 2^-j t^j, q = sum (-1)^j 2^-j s^j, "
                              "j = 0..16, Horner, numba, no fma contraction",
            "command_line": " ".join(sys.argv)}
