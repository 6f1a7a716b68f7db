"""Guard digits in ``similarity.law_stop_time``: at large k the k > 1 branches of the exact law
cancel (F = 1 − 1/(10k²) out of terms of size k², M = 1/(5k) out of terms of size k³), so the
law is evaluated with guard digits growing with log10 k (``closed_forms.guarded``).  Checked
against the independent first-principles reference (``reference.stop_time``, its own F, M and
integrator) at a higher precision."""

import mpmath as mp
import pytest

from contensou_sym import closed_forms, reference, similarity


def _rel(a, b):
    with mp.workdps(40):
        return abs(mp.mpf(a) - mp.mpf(b)) / abs(mp.mpf(b))


@pytest.mark.slow
@pytest.mark.parametrize("mu, u0, v0", [(0.01, 1, 1e4),     # k0 = 1e6
                                        (0.3, 1, 1e5)])     # k0 = 3.3e5, α0 ~ 5μ²/14 not small
def test_law_stop_time_agrees_with_the_reference_at_large_k0(mu, u0, v0):
    got = similarity.law_stop_time(mu, u0, v0, "exact", dps=20)
    want = reference.stop_time(mu, u0, v0, law="exact", dps=25)
    assert _rel(got, want) <= mp.mpf("1e-18"), mp.nstr(_rel(got, want), 5)


@pytest.mark.slow
def test_without_guard_digits_the_same_point_fails(monkeypatch):
    """The check above can fail: with the law at the working precision only, M(k) at k ~ 1e5 has
    lost ~20 of its 30 digits and τ* is off by ~5e-17."""
    monkeypatch.setattr(closed_forms, "guarded", lambda f, dps: f)
    got = similarity.law_stop_time(0.3, 1, 1e5, "exact", dps=20)
    want = reference.stop_time(0.3, 1, 1e5, law="exact", dps=25)
    assert _rel(got, want) > mp.mpf("1e-18")


def test_precision_is_left_alone():
    with mp.workdps(17):
        similarity.law_stop_time(0.2, 1.0, 0.1, "pade", dps=15)
        assert mp.mp.dps == 17
