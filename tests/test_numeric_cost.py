"""The operation-count model (numeric/cost.py) on loops, and the Padé closed form's count.

The expected numbers are counted by hand from the source under the weights of the model
(+ − × and comparisons 1, ÷ 4), not taken from the code's output.
"""

import numpy as np
import pytest

from contensou_sym.numeric import hypergeometric as H
from contensou_sym.numeric import sphere as S
from contensou_sym.numeric.cost import op_count


def _horner_like(x, n):
    acc = 0.0 * x
    for i in range(n):
        acc = acc * x + 1.0 / x
    return acc


def test_loop_needs_its_iteration_count():
    with pytest.raises(ValueError, match="_horner_like has a loop"):
        op_count(_horner_like)


@pytest.mark.parametrize("n", [0, 1, 7])
def test_loop_body_counts_once_per_iteration(n):
    # 0.0*x once; per iteration acc*x, +, 1.0/x: 1 + 1 + 4
    assert op_count(_horner_like, (("_horner_like", n),)) == 1 + 6 * n


def test_series_terms_cost_what_their_loops_do():
    """Per term of H: (k − 1 + e)/k and r·(…) (1 + 1 + 4 + 1), xp·x (1), acc + r·xp/(s + k)
    (1 + 1 + 4 + 1): 15.  Per term of S: (k + d)/(k + 1 − e) and c·(…) (1 + 1 + 1 + 4 + 1), yp·y
    (1), acc + c·yp (2): 11."""
    def per_term(fn, name):
        return op_count(fn, ((name, 2),)) - op_count(fn, ((name, 1),))

    assert per_term(H._h_series, "_h_series") == 15
    assert per_term(H._s_series, "_s_series") == 11


def test_closed_form_cost_counts_the_hypergeometric_series():
    """The term counts at μ = 1 (hypergeometric's docstring: 46 below the split, 47 above, 43 + 52
    for G) times the per-term costs bound the count from below; the rest (a few exp, log1p, the
    logarithms of _stop_time) is less than 40 transcendental calls."""
    big = max(46 * 15, 47 * 11 + 43 * 15 + 52 * 11)
    cost = S.closed_form_cost()
    assert big < cost < big + 40 * 20
    # and it is the count of the series actually run for that batch
    from contensou_sym.numeric._sphere_generated import orbit_constants
    c = orbit_constants(np.array([1.0, 1.0]))
    n = H.terms(c["e"], c["s"], np.array([H.LZ_SPLIT, np.nextafter(H.LZ_SPLIT, np.inf)]))
    assert (n["small"], n["large"], n["g_h"], n["g_s"]) == (46, 47, 43, 52)
