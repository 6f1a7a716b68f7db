"""Every verdict of ``analysis`` and ``paper`` follows from a comparison: fed a deliberately wrong
printed formula or claim it turns to "corrected", fed the derived one it turns to "confirmed"."""

import sympy as sp
import pytest

from contensou_sym import analysis, paper
from contensou_sym.symbols import k, mu, u_0, up, v, v_0
from contensou_sym.verification.verdicts import plain

PI = sp.pi


# ------------------------------------------------------------ the expansions after (1.3)

@pytest.mark.parametrize("at, main, order, status", [
    ("0", 3 * PI * k / 8, 2, "corrected"),                 # as printed: the remainder is O(k³)
    ("0", 3 * PI * k / 8, 3, "confirmed"),                 # the derived, sharp form
    ("0", 3 * PI * k / 8 - 3 * PI * k**3 / 32, 4, "corrected"),   # the series ends: no k⁴ term
    ("0", 3 * PI * k / 7, 3, "corrected"),                 # wrong leading coefficient
    ("0", 3 * PI * k / 8, 4, "corrected"),                 # false: the k³ term is missing
    ("oo", 1 - 1 / (10 * k**2), -3, "corrected"),          # as printed: the remainder is O(1/k⁴)
    ("oo", 1 - 1 / (10 * k**2), -4, "confirmed"),          # the derived, sharp form
    ("oo", 1 - 1 / (9 * k**2), -4, "corrected"),           # wrong coefficient
    ("oo", sp.Integer(1), -2, "confirmed"),                # F = 1 + O(1/k²) is sharp
    ("oo", sp.Integer(1), -1, "corrected"),                # true but not sharp
])
def test_expansion_verdict(at, main, order, status):
    got, detail = paper.expansion_verdict("force", at, main, order)
    assert got == status, detail


def test_expansion_verdict_names_what_is_wrong():
    _, detail = paper.expansion_verdict("force", "0", 3 * PI * k / 7, 3)
    assert "not 3*pi*k/7" in plain(detail) and 3 * PI * k / 7 in detail   # the parts of a note: text and values
    _, detail = paper.expansion_verdict("force", "0", 3 * PI * k / 8, 2)
    assert "no k² term" in plain(detail) and "O(k³)" in plain(detail)


def test_claims_follow_the_printed_expansions(monkeypatch):
    assert paper.claim_force_small_k().status == "corrected"
    assert paper.claim_force_large_k().status == "corrected"
    # the derived sharp forms fed as "printed"
    monkeypatch.setattr(paper, "printed_force_small_k", lambda: (3 * PI * k / 8, 3))
    monkeypatch.setattr(paper, "printed_force_large_k", lambda: (1 - 1 / (10 * k**2), -4))
    assert paper.claim_force_small_k().status == "confirmed"
    assert paper.claim_force_large_k().status == "confirmed"
    # a wrong leading term
    monkeypatch.setattr(paper, "printed_force_small_k", lambda: (3 * PI * k / 16, 3))
    assert paper.claim_force_small_k().status == "corrected"


def test_moment_claims_follow_the_printed_values(monkeypatch):
    assert paper.claim_moment_at_zero().status == "confirmed"
    assert paper.claim_moment_large_k().status == "confirmed"
    monkeypatch.setattr(paper, "printed_moment_at_zero", lambda: 3 * PI / 17)
    monkeypatch.setattr(paper, "printed_moment_large_k", lambda: 1 / (4 * k))
    assert paper.claim_moment_at_zero().status == "corrected"
    assert paper.claim_moment_large_k().status == "corrected"


def test_compare_confirms_the_derived_formula_fed_as_printed():
    from contensou_sym import contact

    inner = contact.branches("force")[0]
    assert paper.compare("derived as printed", inner, inner, "differs").status == "confirmed"
    assert paper.compare("mutant", inner + k**5 / 1000, inner, "differs").status == "corrected"


# ------------------------------------------------------------ the Padé fits

def test_fairly_well_is_a_comparison_with_the_stated_reading():
    assert paper.fairly_well_verdict({"force": -0.3914, "moment": -0.4834}) == "corrected"
    assert paper.fairly_well_verdict({"force": 0.05, "moment": -0.08}) == "confirmed"
    assert paper.fairly_well_verdict({"force": 0.05, "moment": -0.11}) == "corrected"
    assert paper.fairly_well_verdict({"force": 0.0, "moment": 0.0}) == "confirmed"   # the law itself


def test_the_verdict_on_the_fits_uses_the_printed_formulas():
    from contensou_sym import pade

    fits = paper.printed_fits_in_k()
    assert sp.simplify(fits["force"] - pade.force_pade()) == 0
    assert sp.simplify(fits["moment"] - pade.moment_pade()) == 0


# ------------------------------------------------------------ section 2

def _derived_27():
    from contensou_sym import similarity

    h = similarity.homogeneous_system()
    return [h["du/dbeta"], h["dv/dbeta"]]


def test_right_hand_side_reading():
    assert paper.right_hand_side_verdict(_derived_27(), (up, v)) == "reconstructed"
    # definite (elliptic) quadratic forms: the literal reading
    assert paper.right_hand_side_verdict([-(up**2 + v**2), -(2 * up**2 + up * v + v**2)], (up, v)) == "confirmed"
    # not homogeneous
    assert paper.right_hand_side_verdict([-up * (1 + v), -v**2], (up, v)) == "corrected"


def test_particular_ray():
    from contensou_sym import similarity

    rays = similarity.ray_solutions()
    assert paper.particular_ray_verdict(rays) == "corrected"
    assert paper.particular_ray_verdict(rays + [(1 / mu, 1 / (mu + 1))]) == "confirmed"
    assert paper.particular_ray_verdict([(1 - 2 * mu, 1)]) == "corrected"   # inside only for μ < 1/2


def test_vanish_together():
    zero, one = sp.Integer(0), sp.Integer(1)
    assert paper.vanish_together_verdict((zero, zero), (zero, zero), (one, mu)) == "confirmed"
    assert paper.vanish_together_verdict((zero, mu), (zero, zero), (one, one)) == "corrected"   # not the slip time
    assert paper.vanish_together_verdict((zero, zero), (mu, zero), (one, one)) == "corrected"   # an axis is left
    assert paper.vanish_together_verdict((zero, zero), (zero, zero), (one, -one)) == "corrected"


def test_small_mu_verdict():
    from contensou_sym import similarity

    exact = similarity.stop_time()
    order0 = 16 * u_0 / (5 * mu) + 3 * PI * v_0 / 7
    order1 = order0 + sp.Rational(24, 35) * mu * u_0 * sp.log(1 + 15 * PI * v_0 / (16 * mu * u_0))
    assert paper.small_mu_verdict(order0, exact)[0] == "corrected"         # error O(μ²): too slow
    assert paper.small_mu_verdict(order1, exact, rate=3)[0] == "confirmed"  # error O(μ⁴)
    assert paper.small_mu_verdict(order1, exact, rate=5)[0] == "corrected"
    assert paper.small_mu_verdict(exact, exact)[0] == "corrected"          # not simpler (₂F₁)


def test_statuses_are_not_typed_in():
    """No Verdict in analysis.py and paper.py is built with a literal status (directly or through
    paper.erratum), except in paper.compare, whose two returns are the two branches of its comparison."""
    import ast
    import inspect

    for mod in (analysis, paper):
        tree = ast.parse(inspect.getsource(mod))
        literal = []
        for fn in ast.walk(tree):
            if not isinstance(fn, ast.FunctionDef) or fn.name == "compare":
                continue
            for node in ast.walk(fn):
                if isinstance(node, ast.Call) and getattr(node.func, "id", None) in ("Verdict", "erratum"):
                    at = {"Verdict": 2, "erratum": 1}[node.func.id]    # Verdict(subject, equation, status, …)
                    status = node.args[at] if len(node.args) > at else next(
                        (kw.value for kw in node.keywords if kw.arg == "status"), None)
                    if isinstance(status, ast.Constant):
                        literal.append((fn.name, node.lineno, status.value))
        assert not literal, (mod.__name__, literal)


def test_the_literal_status_check_can_fail():
    import ast

    src = 'def f():\n    return erratum("(2.8) x", "confirmed", "p", "d", "n")\n'
    calls = [n for n in ast.walk(ast.parse(src)) if isinstance(n, ast.Call)]
    assert isinstance(calls[0].args[1], ast.Constant) and calls[0].args[1].value == "confirmed"
