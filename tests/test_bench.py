"""The benchmark harness and its speed baselines (timings themselves are never asserted: speed lives
in benchmarks/)."""

import json
import math
from fractions import Fraction

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from contensou_sym import bench
from contensou_sym import bench_baselines as bb


def test_interleaved_times_warms_up_then_calls_each_function_reps_times_per_round():
    calls = {"a": 0, "b": 0}

    def make(name):
        def f():
            calls[name] += 1
        return f

    times = bench.interleaved_times({"a": make("a"), "b": make("b")}, rounds=4, reps=3)
    assert calls == {"a": 1 + 4 * 3, "b": 1 + 4 * 3}
    assert {k: len(v) for k, v in times.items()} == {"a": 4, "b": 4}
    assert all(t >= 0 for v in times.values() for t in v)
    calls.update(a=0, b=0)
    bench.interleaved_times({"a": make("a"), "b": make("b")}, rounds=2, reps={"a": 5})
    assert calls == {"a": 1 + 2 * 5, "b": 1 + 2 * 1}


# ------------------------------------------------------------------ the speed baselines ---------


def _points() -> np.ndarray:
    """The timing grid of the loop, both ends of [0, 1], subnormal and tiny t, random t."""
    return np.concatenate([bb.reference_input(997), [0.0, 5e-324, 1e-310, 1e-300, 0.25, 0.5, 1.0,
                                                     np.nextafter(1.0, 0.0)],
                           np.random.default_rng(5).uniform(0, 1, 3000)])


def test_reference_loop_coefficients_are_the_documented_dyadics():
    assert len(bb.P_COEFFS) == len(bb.Q_COEFFS) == bb.DEGREE + 1 == 17
    assert [Fraction(c) for c in bb.P_COEFFS] == [Fraction(1, 2**j) for j in range(17)]
    assert [Fraction(c) for c in bb.Q_COEFFS] == [Fraction((-1) ** j, 2**j) for j in range(17)]
    t = sp.Symbol("t")
    p = sum(sp.Rational(Fraction(c).numerator, Fraction(c).denominator) * t**j for j, c in enumerate(bb.P_COEFFS))
    q = sum(sp.Rational(Fraction(c).numerator, Fraction(c).denominator) * t**j for j, c in enumerate(bb.Q_COEFFS))
    # the closed forms the module's comments give
    assert sp.simplify(p - (1 - (t / 2) ** 17) / (1 - t / 2)) == 0
    assert sp.simplify(q - (1 + (t / 2) ** 17) / (1 + t / 2)) == 0


def _emulated(x: float) -> float:
    """The docstring's operation sequence in mpmath at 53 bits, each operation rounded once to
    nearest (float64's rounding for the normal numbers that occur here)."""
    with mp.workprec(53):
        t = mp.mpf(x)
        s = mp.sqrt(t)
        p = mp.mpf(bb.P_COEFFS[-1])
        for c in bb.P_COEFFS[-2::-1]:
            p = p * t
            p = p + c
        q = mp.mpf(bb.Q_COEFFS[-1])
        for c in bb.Q_COEFFS[-2::-1]:
            q = q * s
            q = q + c
        return float(p + q)


def test_reference_loop_is_the_documented_sequence_of_roundings():
    """Bit for bit the docstring's Horner sums, one rounding per * and + (no fma, no reordering)."""
    pytest.importorskip("numba")
    ts = _points()
    got = bb.reference_loop(ts)
    want = np.array([_emulated(float(x)) for x in ts])
    assert np.array_equal(got, want)


def test_the_roundings_check_sees_a_contracted_loop():
    """The same loop compiled with fma contraction differs from the emulation somewhere: the check
    above can fail."""
    numba = pytest.importorskip("numba")
    fused = numba.njit(fastmath={"contract"})(bb._reference_loop_py)
    ts = _points()
    out = np.empty_like(ts)
    fused(ts, out)
    want = np.array([_emulated(float(x)) for x in ts])
    assert not np.array_equal(out, want)


def test_reference_loop_is_within_the_horner_bound_of_the_exact_formula():
    """Against the exact p(t) + q(fl(√t)) (mpmath, 50 digits): |error| ≤ u|p + q| + (1 + u)γ_32
    (Σ|p_j|t^j + Σ|q_j|s^j), the a-priori bound of two degree-16 Horner sums and one add."""
    pytest.importorskip("numba")
    ts = _points()
    got = bb.reference_loop(ts)
    u = mp.mpf(2) ** -53
    gamma = 32 * u / (1 - 32 * u)
    worst = 0.0
    with mp.workdps(50):
        for x, g in zip(ts, got):
            t, s = mp.mpf(float(x)), mp.mpf(math.sqrt(float(x)))
            exact = mp.polyval(list(bb.P_COEFFS[::-1]), t) + mp.polyval(list(bb.Q_COEFFS[::-1]), s)
            absum = mp.polyval([abs(c) for c in bb.P_COEFFS[::-1]], t) + \
                mp.polyval([abs(c) for c in bb.Q_COEFFS[::-1]], s)
            err = abs(mp.mpf(float(g)) - exact)
            assert err <= u * abs(exact) + (1 + u) * gamma * absum
            worst = max(worst, float(err / (u * abs(exact))))
    assert worst < 8   # well-conditioned sums: a few units of 2^-53 in practice


def test_baseline_functions_time_both_baselines_on_n_values():
    pytest.importorskip("numba")
    fns = bb.baseline_functions(64)
    assert tuple(fns) == bb.BASELINES
    assert all(np.shape(f()) == (64,) for f in fns.values())
    x = np.linspace(-1, 1, 10)
    assert np.array_equal(bb.baseline_functions(10, x)["np.arcsin"](), np.arcsin(x))
    with pytest.raises(ValueError, match="arcsin_input"):
        bb.baseline_functions(11, x)


def test_machine_names_cpu_simd_and_versions():
    m = bb.machine()
    assert set(m) >= {"cpu", "virtual_machine", "logical_cpus", "usable_cpus", "load_average_1min", "system", "numpy_simd",
                      "python", "numpy", "numba", "backend"}
    assert m["cpu"] and m["logical_cpus"] >= 1 and m["numpy"] == np.__version__
    simd = m["numpy_simd"]
    assert set(simd) == {"baseline", "found", "not_found", "avx512"}
    assert all(isinstance(f, str) for f in simd["baseline"] + simd["found"] + simd["not_found"])
    assert simd["avx512"] in (True, False, None)
    line = bb.describe_machine(m)
    assert m["cpu"] in line and f"numpy {np.__version__}" in line and "SIMD" in line
    json.dumps(bb.metadata_record({"np.arcsin": 3.0, "reference loop": 1.5}, 100, "median"))


def test_machine_degrades_without_numpys_cpu_tables(monkeypatch):
    monkeypatch.setattr(bb, "_numpy_cpu_tables", lambda: None)
    simd = bb.numpy_simd()
    assert simd == {"baseline": [], "found": [], "not_found": [], "avx512": None}
    assert "not reported" in bb.describe_machine(bb.machine())


def test_header_and_ratio_cells_give_both_baselines():
    base = {"np.arcsin": 20.0, "reference loop": 4.0}
    head = "\n".join(bb.speed_header(base, "1000 values", "median of 5 interleaved rounds"))
    assert "np.arcsin 20 ns/value" in head and "reference loop" in head and "4 ns/value" in head
    assert "Machine:" in head and "this machine" in head
    assert bb.ratios(40.0, base) == (2.0, 10.0)
    assert bb.ratio_cells(40.0, base) == "2 | 10"
    assert bb.ratio_cells(40.0, {"np.arcsin": 20.0}) == "2 | n/a"
    assert "n/a" in "\n".join(bb.speed_header({"np.arcsin": 20.0}, "10 values", "fastest"))
    assert "Machine:" not in "\n".join(bb.speed_header(base, "10 values", "fastest", machine_line=False))
