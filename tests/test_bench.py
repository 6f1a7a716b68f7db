"""The benchmark harness (timings themselves are never asserted: speed lives in benchmarks/)."""

from contensou_sym import bench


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
