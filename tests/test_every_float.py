"""Every finite float64 k: the friction kernels, the Padé fits and the ladder laws from the
smallest subnormal to the largest float, on both paths (numba loops and NumPy twins), against
mpmath; the dimensional law at huge and tiny k; the float64 edges of every intermediate.

Accuracy is in ulps of the reference rounded to float64 (:func:`contensou_sym.oracle.ulp_error`),
which for a subnormal reference is the subnormal grid 2^-1074: F, M, M_h within 3 ulp
everywhere, M ≈ 1/(5k) within 3 ulp of the subnormal grid where it is subnormal (k ≳ 9e306).
The ladder laws are held to their rounding bound (tests/test_numeric_laws.py), which is above
3 ulp where their Horner sums cancel (see ``test_ladder_laws_whole_range``).
"""

from __future__ import annotations

import math
import os
import subprocess
import sys

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

import contensou_sym.numeric as cn
from contensou_sym import contact, stable_forms
from contensou_sym.verification import oracle
from contensou_sym.numeric import _generated as g
from contensou_sym.numeric import laws
from contensou_sym.symbols import k as K

DMAX = float(np.finfo(np.float64).max)
TINY = 2.0**-1074
MAX_ULP = oracle.ULP_BOUND["force"]  # the same 3 ulp for every kernel of the law (oracle.ULP_BOUND)
NAMES = ("force", "moment", "moment_about_ic")


def _around(x: float, n: int = 4) -> list[float]:
    """x and its n float neighbours on either side (those ≥ 0 and finite)."""
    lo, hi = [x], [x]
    for _ in range(n):
        lo.append(math.nextafter(lo[-1], 0.0))
        hi.append(math.nextafter(hi[-1], math.inf))
    return sorted({v for v in lo + hi if 0 <= v <= DMAX})


_rng = np.random.default_rng(20261216)
# the top binade [2^1023, DBL_MAX], uniform (m·2^1023, m in [1, 2): exact, the same points on every
# machine), with both ends and their neighbours
TOP = np.unique(np.concatenate([np.ldexp(_rng.uniform(1.0, 2.0, 20000), 1023),
                                _around(DMAX, 8), _around(2.0**1023, 8)]))
TOP = TOP[(TOP >= 2.0**1023) & (TOP <= DMAX)]

# where an intermediate of some kernel over- or underflows, or a piece or clip starts
EDGES = {
    "k*k overflows (z = 1/k^2 before the clip)": math.sqrt(DMAX),
    "5k overflows (M = 1/(5k) before the fix)": DMAX / 5,
    "15 pi k overflows (fit 1.6)": DMAX / (15 * math.pi),
    "3 pi k overflows (fit 1.4)": DMAX / (3 * math.pi),
    "Dekker's split 134217729 k overflows": DMAX / 134217729.0,
    "1/k^2 becomes subnormal": 2.0**511,
    "1/k^2 underflows to 0": 2.0**537,
    "M = 1/(5k) becomes subnormal": 2.0**1022 / 5,
    "1/(1 + k) becomes subnormal (ladder M)": 2.0**1022,
    "z clip Z_CLIP_K": float(stable_forms.Z_CLIP_K),
    "Pade far form 2^1000": float(stable_forms.PADE_BIG),
    "ladder F clip 1e300": 1e300,
    "t = k/(1 + k) rounds to 1": 2.0**53,
    "contact_friction leading terms 2^64": 2.0**64,
    "the smallest normal": 2.0**-1022,
    "F = 1.18 k becomes subnormal": 2.0**-1022 / 1.1780972450961724,
}
EDGE_KS = np.unique(np.concatenate([_around(x) for x in EDGES.values()] + [[0.0, TINY, 2 * TINY, 3 * TINY]]))

# everything else: log-uniform over all positive floats, dense subnormals, both sides of k = 1
# down to single ulps (tests/test_numeric_friction.py samples 1 ± [1e-12, 1e-2] and the piece
# boundaries ± 4 ulp, and only three subnormals)
WHOLE = np.unique(np.concatenate([
    np.exp(_rng.uniform(math.log(TINY), math.log(DMAX), 3000)),
    np.exp(_rng.uniform(math.log(TINY), math.log(2.0**-1022), 1500)),     # subnormal k
    np.exp(_rng.uniform(math.log(2.0**-1022), math.log(1e-300), 300)),
    np.exp(_rng.uniform(math.log(1e300), math.log(2.0**1023), 300)),
    1 - 10 ** _rng.uniform(-16.3, -12, 400), 1 + 10 ** _rng.uniform(-15.7, -12, 400),
    [math.nextafter(1.0, 0.0) - j * 2.0**-53 for j in range(16)],
    [1.0 + j * 2.0**-52 for j in range(17)],
]))
WHOLE = WHOLE[np.isfinite(WHOLE)]


# ------------------------------------------------------------------ references ------------------

_s = sp.Symbol("s", positive=True)


def _far_coeffs(name: str) -> list[tuple[int, sp.Rational]]:
    """(power of s = 1/k, coefficient) of the first terms of the closed form's series at k = ∞
    (sympy.series of the k > 1 branch, as oracle.reference uses), exact rationals."""
    _, outer = contact.branches(name)
    e_s = outer.subs(K, 1 / _s).subs(sp.sqrt(-1 + _s**-2), sp.sqrt(1 - _s**2) / _s)
    ser = sp.expand(sp.series(e_s, _s, 0, 8).removeO())
    out = []
    for term in sp.Add.make_args(ser):
        c, pw = term.as_coeff_exponent(_s)
        assert c.is_Rational, term
        out.append((int(pw), c))
    return sorted(out)


_FAR = {}


def _far_reference(name: str, ks: np.ndarray) -> list:
    """The series at k = ∞ to s^7 (the omitted terms are below (1/k)^8 ≤ 2^-8000 relative for
    k ≥ 2^1000), at 40 digits: a fast reference for the top binade, checked against
    oracle.reference in test_far_reference_is_the_reference."""
    if name not in _FAR:
        _FAR[name] = _far_coeffs(name)
    out = []
    with mp.workdps(40):
        terms = [(pw, mp.mpf(int(c.p)) / int(c.q)) for pw, c in _FAR[name]]
        for x in ks:
            s = 1 / mp.mpf(float(x))
            out.append(sum(c * s**pw for pw, c in terms))
    return out


def _reference(name: str, ks: np.ndarray) -> list:
    """F, M, M_h at float k: oracle.reference (the closed forms in mpmath with guard digits),
    the series at infinity from 2^1000 on."""
    ks = np.asarray(ks, dtype=float)
    far = ks >= 2.0**1000
    out = [None] * len(ks)
    for i, r in zip(np.flatnonzero(far), _far_reference(name, ks[far])):
        out[i] = r
    for i in np.flatnonzero(~far):
        out[i] = oracle.reference(name, float(ks[i]))
    return out


def _pade_reference(name: str, ks: np.ndarray) -> list:
    """The fits (1.4) 3πk/(8 + 3πk) and (1.6) 3π/(16 + 15πk) in mpmath, at 40 digits."""
    out = []
    with mp.workdps(40):
        for x in ks:
            if math.isinf(x):
                out.append(mp.mpf(1) if name == "force_pade" else mp.mpf(0))
                continue
            kk = mp.mpf(float(x))
            out.append(3 * mp.pi * kk / (8 + 3 * mp.pi * kk) if name == "force_pade"
                       else 3 * mp.pi / (16 + 15 * mp.pi * kk))
    return out


REFS: dict[tuple[str, str], list] = {}


def refs(name: str, sample: str) -> list:
    """Cached references of ``name`` (a kernel or a fit) on the sample TOP, EDGES or WHOLE."""
    key = (name, sample)
    if key not in REFS:
        ks = SAMPLES[sample]
        REFS[key] = _pade_reference(name, ks) if name.endswith("_pade") else _reference(name, ks)
    return REFS[key]


SAMPLES = {"top": TOP, "edges": EDGE_KS, "whole": WHOLE}


# ------------------------------------------------------------------ the kernels -----------------

def _api(name: str, ks: np.ndarray) -> np.ndarray:
    """The public function (numba loops when numba is installed, else the NumPy twins)."""
    if name.startswith("friction:"):
        return cn.friction(ks)["FM".index(name[-1])]
    return getattr(cn, name)(ks)


def _array(name: str, ks: np.ndarray) -> np.ndarray:
    """The generated NumPy twin, called directly, with every floating-point trap but underflow
    raising: the NumPy path must neither overflow nor divide by zero nor make a NaN."""
    with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
        if name.startswith("friction:"):
            return g.friction_array(ks)["FM".index(name[-1])]
        return np.broadcast_to(getattr(g, f"{name}_array")(ks)[0], ks.shape)


KERNELS = ("force", "moment", "moment_about_ic", "friction:F", "friction:M", "force_pade", "moment_pade")


def _quantity(kernel: str) -> str:
    return {"friction:F": "force", "friction:M": "moment"}.get(kernel, kernel)


def _worst(values: np.ndarray, ref: list, ks: np.ndarray) -> tuple[float, float]:
    err = oracle.ulp_error(values, ref)
    i = int(np.argmax(err))
    return float(err[i]), float(ks[i])


@pytest.mark.parametrize("sample", ["top", "edges", "whole"])
@pytest.mark.parametrize("path", ["api", "array"])
@pytest.mark.parametrize("kernel", KERNELS)
def test_kernel_within_3_ulp(kernel, path, sample):
    ks = SAMPLES[sample]
    vals = (_api if path == "api" else _array)(kernel, ks)
    err, at = _worst(vals, refs(_quantity(kernel), sample), ks)
    assert err <= MAX_ULP, f"{kernel} ({path}, {sample}): {err:.3g} ulp at k = {at!r}"


def test_far_reference_is_the_reference():
    """The short series used for the top binade agrees with oracle.reference (the closed forms'
    14-order series at 60 digits) to 30 digits there."""
    ks = np.concatenate([TOP[::97], [2.0**1000, DMAX]])
    for name in NAMES:
        with mp.workdps(40):
            for a, b in zip(_far_reference(name, ks), (oracle.reference(name, float(x)) for x in ks)):
                assert abs(a - b) <= mp.mpf(10) ** -30 * abs(b)


def test_moment_is_positive_and_decreasing_to_the_largest_float():
    """M ≈ 1/(5k) stays a positive (subnormal) number up to DBL_MAX and decreases (to rounding);
    the fit (1.6) too.  Before the fix M was 0 beyond DBL_MAX/5 ≈ 3.6e307."""
    ks = np.concatenate([EDGE_KS[EDGE_KS > 1e306], TOP])
    ks.sort()
    for fn in (cn.moment, cn.moment_pade, lambda x: cn.friction(x)[1]):
        m = fn(ks)
        assert np.all(m > 0)
        assert np.all(np.diff(m) <= 0)
    assert cn.moment(DMAX) == pytest.approx((1 / 5) / DMAX, rel=1e-14, abs=4 * TINY)
    assert cn.moment(5e307) == pytest.approx(4e-309, rel=1e-14, abs=4 * TINY)


def test_limits_at_infinity():
    inf = np.array([np.inf])
    for path in (_api, _array):
        assert path("force", inf)[0] == 1.0 and path("moment", inf)[0] == 0.0
        assert path("moment_about_ic", inf)[0] == np.inf
        assert path("friction:F", inf)[0] == 1.0 and path("friction:M", inf)[0] == 0.0
        assert path("force_pade", inf)[0] == 1.0 and path("moment_pade", inf)[0] == 0.0
    for r in laws._LADDER:
        assert r(np.inf) == (0.0 if r.quantity == "moment" else r(DMAX))


def test_z_clip_changes_no_result():
    """z = 1/k² is computed from min(k, Z_CLIP_K); the generator proves the computed series is
    exactly 1 beyond the clip with either z (stable_forms.far_clip_holds, run by every regeneration
    and so by tests/test_codegen.py), so F = 1, M = (1/5)/k, M_h = k there, bit for bit."""
    ks = np.concatenate([_around(float(stable_forms.Z_CLIP_K))[4:], 10 ** np.linspace(10, 308, 300), TOP[::50]])
    for path in (_api, _array):
        assert np.all(path("force", ks) == 1.0)
        assert np.array_equal(path("moment", ks), (1 / 5) / ks)
        assert np.array_equal(path("moment_about_ic", ks), ks)


# ------------------------------------------------------------------ the ladder laws -------------

def _law_exact(r, x: float):
    """The law as committed (its float64 coefficients, exactly) at float k, in mpmath."""
    with mp.workdps(40):
        if math.isinf(x):
            t, w = mp.mpf(1), mp.mpf(0)
        else:
            kk = mp.mpf(x)
            t, w = kk / (1 + kk), 1 / (1 + kk)
        P = mp.polyval([mp.mpf(c) for c in r.num][::-1], t)
        Q = mp.polyval([mp.mpf(c) for c in r.den][::-1], t)
        return (t if r.quantity == "force" else w) * P / Q


def _law_top(r, ks: np.ndarray) -> list:
    """The law on k ≥ 2^1023, where w = 1/(1 + k) ≤ 2^-1023: P(t)/Q(t) = P(1)/Q(1) to ~300
    digits, so F = R(1)(1 − w), M = R(1) w (checked against _law_exact in the test)."""
    with mp.workdps(40):
        R1 = mp.fsum(mp.mpf(c) for c in r.num) / mp.fsum(mp.mpf(c) for c in r.den)
        out = []
        for x in ks:
            w = 1 / (1 + mp.mpf(float(x)))
            out.append(R1 * (1 - w) if r.quantity == "force" else R1 * w)
    return out


def _law_bound(r, ks: np.ndarray) -> np.ndarray:
    """The relative rounding bound of tests/test_numeric_laws.py at t = k/(1 + k), in float64
    (a tolerance: its own rounding does not matter)."""
    u = 2.0**-53
    kc = np.minimum(ks, 1e300)
    t = kc / (1.0 + kc)

    def cond(c):
        return sum(abs(cj) * t**j for j, cj in enumerate(c)) / np.abs(sum(cj * t**j for j, cj in enumerate(c)))
    return (2 * r.n + 3) * u * (cond(r.num) + cond(r.den)) + 6 * u


def _check_law(r, vals: np.ndarray, ks: np.ndarray, ref: list) -> None:
    """|value − law| ≤ (bound + 2⁻⁵³)·|law| + 3·2^-1074 (the 2⁻⁵³: the law rounded to float64
    for the comparison; the last term: roundings in the subnormal grid where M is subnormal)."""
    want = np.array([float(x) for x in ref])
    err = np.abs(vals - want)
    tol = (_law_bound(r, ks) + 2.0**-53) * np.abs(want) + 3 * TINY
    bad = ~(err <= tol)
    assert not bad.any(), f"{r.key} at k = {ks[bad][:3]}: {vals[bad][:3]} vs {want[bad][:3]}"


LAW_IDS = [r.key for r in laws._LADDER]


@pytest.mark.parametrize("r", laws._LADDER, ids=LAW_IDS)
def test_ladder_laws_top_binade(r):
    ks = np.concatenate([TOP[::4], TOP[-9:]])
    ref = _law_top(r, ks)
    for x, want in zip(ks[::250], ref[::250]):  # the shortcut is the law
        with mp.workdps(40):
            assert abs(_law_exact(r, float(x)) - want) <= mp.mpf(10) ** -35 * abs(want)
    for vals in (r(ks), getattr(laws._gen, r.key.replace(":", "_") + "_array")(ks)):
        assert np.all(np.isfinite(vals)) and (r.quantity == "force" or np.all(vals > 0))
        _check_law(r, vals, ks, ref)


@pytest.mark.parametrize("r", laws._LADDER, ids=LAW_IDS)
def test_ladder_laws_whole_range(r):
    """All floats (and the edges), both paths, within the law's rounding bound.  That bound,
    not 3 ulp: evaluated in Horner form in t, laws whose coefficients cancel near t = 1/2 lose
    up to ~9000 ulp there (minimax[6/7] at k = 1, 2e-12 relative; their certified errors against
    the exact law are ≥ 1e-4)."""
    ks = np.concatenate([WHOLE[::6], EDGE_KS, [np.inf]])
    ref = [_law_exact(r, float(x)) for x in ks]
    arr = getattr(laws._gen, r.key.replace(":", "_") + "_array")
    with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
        array_vals = arr(ks)
    for vals in (r(ks), array_vals):
        _check_law(r, vals, ks, ref)


@pytest.mark.parametrize("tol", [0.5, 1e-2, 1e-3, 1e-4, 1e-15])
def test_law_of_tol_on_the_top_binade(tol):
    """numeric.law(tol) is a ladder rung or the exact law, value for value."""
    chosen = cn.law(tol)
    for q, rung, exact in (("force", chosen.force_law, cn.force), ("moment", chosen.moment_law, cn.moment)):
        got = getattr(chosen, q)(TOP)
        assert np.array_equal(got, (rung or exact)(TOP))
        if rung is None:
            err, at = _worst(got, refs(q, "top"), TOP)
            assert err <= MAX_ULP, f"law({tol}).{q}: {err:.3g} ulp at {at!r}"


# ------------------------------------------------------------------ the NumPy path, in a process --

_SUBPROCESS = r"""
import json, sys
import numpy as np
import contensou_sym.numeric as cn
from contensou_sym.numeric import laws
ks = np.load(sys.argv[1])
out = {"backend": cn.backend()}
for name in ("force", "moment", "moment_about_ic", "force_pade", "moment_pade"):
    out[name] = getattr(cn, name)(ks)
out["friction:F"], out["friction:M"] = cn.friction(ks)
for r in laws._LADDER:
    out[r.key] = r(ks)
chosen = cn.law(1e-3)
out["law:force"], out["law:moment"] = chosen.force(ks), chosen.moment(ks)
np.savez(sys.argv[2], **{k: np.asarray(v) for k, v in out.items()})
"""


@pytest.fixture(scope="module")
def numpy_process(tmp_path_factory):
    """All kernels and laws on TOP, EDGES and WHOLE with CONTENSOU_SYM_NO_NUMBA=1, in a fresh
    interpreter with every warning an error (-W error: a NumPy overflow would fail it)."""
    d = tmp_path_factory.mktemp("numpy_path")
    ks = np.concatenate([TOP, EDGE_KS, WHOLE, [np.inf]])
    np.save(d / "ks.npy", ks)
    env = dict(os.environ, CONTENSOU_SYM_NO_NUMBA="1")
    run = subprocess.run([sys.executable, "-W", "error", "-c", _SUBPROCESS, str(d / "ks.npy"), str(d / "out.npz")],
                         env=env, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return ks, dict(np.load(d / "out.npz"))


def test_numpy_process_gives_the_array_numbers(numpy_process):
    """The package without numba gives the generated NumPy twins' numbers, bit for bit (those
    are checked against mpmath above), and the ladder laws within their bound."""
    ks, out = numpy_process
    assert str(out["backend"]) == "numpy"
    for kernel in KERNELS:
        with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
            want = _array(kernel, ks)
        same = (out[kernel] == want) | (np.isnan(out[kernel]) & np.isnan(want))
        assert same.all(), f"{kernel}: differs at k = {ks[~same][:3]}"
    for r in laws._LADDER:
        np.testing.assert_array_equal(out[r.key], getattr(laws._gen, r.key.replace(":", "_") + "_array")(ks))
    chosen = cn.law(1e-3)
    for q in ("force", "moment"):
        rung = getattr(chosen, f"{q}_law")
        want = getattr(laws._gen, rung.key.replace(":", "_") + "_array")(ks) if rung else _array(q, ks)
        np.testing.assert_array_equal(out[f"law:{q}"], want)


def test_numpy_process_top_binade_within_3_ulp(numpy_process):
    ks, out = numpy_process
    for kernel in KERNELS:
        err, at = _worst(out[kernel][: len(TOP)], refs(_quantity(kernel), "top"), TOP)
        assert err <= MAX_ULP, f"{kernel} (numpy process): {err:.3g} ulp at k = {at!r}"


# ------------------------------------------------------------------ the dimensional law ---------

def _law_mp(name: str, kk) -> mp.mpf:
    """F or M at an mpmath k (exact, not rounded to float), at ≥ 40 digits: the closed form with
    its guard digits below 1e8, the series at ∞ (to O(k^-14)) above."""
    from contensou_sym import closed_forms

    if mp.isinf(kk):
        return oracle.LIMITS[name]
    if kk < 1e8:
        return closed_forms.law_value(name, kk, 50)
    with mp.workdps(60):
        return +oracle.series_at_infinity(name)(1 / kk)


def _pade_mp(name: str, kk) -> mp.mpf:
    with mp.workdps(40):
        if mp.isinf(kk):
            return mp.mpf(1) if name == "force" else mp.mpf(0)
        return 3 * mp.pi * kk / (8 + 3 * mp.pi * kk) if name == "force" else 3 * mp.pi / (16 + 15 * mp.pi * kk)


def _expected(v, w, e, N, f, law):
    """(force vector, moment) of the law at the exact inputs, in mpmath."""
    ev = _law_mp if law == "exact" else _pade_mp
    with mp.workdps(60):
        vx, vy, w, e, N, f = (mp.mpf(float(a)) for a in (v[0], v[1], w, e, N, f))
        speed = mp.sqrt(vx * vx + vy * vy)
        kk = speed / (e * abs(w)) if w != 0 else mp.inf
        F, M = ev("force", kk), ev("moment", kk)
        force = [-N * f * F * c / speed if speed else mp.mpf(0) for c in (vx, vy)]
        return force, -N * f * e * M * mp.sign(w)


def _close(got: float, want, rel: float = 4e-15) -> bool:
    """Within ``rel`` (about 18 ulp: F or M, k and the products) or 4 units of 2^-1074."""
    with mp.workdps(60):
        return abs(mp.mpf(float(got)) - want) <= rel * abs(want) + 4 * mp.mpf(TINY)


CONTACT_CASES = [
    # v, omega, eps, N, f: what breaks without scaling
    ((1e300, 0.0), 1e-10, 1.0, 1e300, 1.0),          # k = 1e310 overflows; moment 2e-11
    ((1.5e308, 1.5e308), 1.0, 1.0, 1.0, 0.5),        # |v| overflows; the force keeps its direction
    ((-1.5e308, 1e308), -2.0, 3.0, 7.0, 0.5),
    ((1.0, 0.0), 1e-320, 1.0, 1e300, 1.0),           # subnormal omega: k = 1e320
    ((1e-20, 0.0), 1e-160, 1e-160, 1e300, 1.0),      # eps·omega subnormal: k = 1e300 to all digits
    ((1e-20, 0.0), 1e-200, 1e-200, 1.0, 1.0),        # eps·omega underflows: k = 1e380, moment 0
    ((1e-300, 0.0), 1e300, 1.0, 1e300, 1.0),         # k = 1e-600 underflows; force 1.2e-300
    ((5e-324, 0.0), 1.0, 1.0, 1e300, 1.0),           # subnormal v
    ((3.0, 4.0), 2.0, 0.5, 10.0, 0.3),               # ordinary
    ((2.0**64, 0.0), 1.0, 1.0, 1.0, 1.0),            # the leading-term switches
    ((math.nextafter(2.0**64, 0), 0.0), 1.0, 1.0, 1.0, 1.0),
    ((2.0**-64, 0.0), 1.0, 1.0, 1.0, 1.0),
    ((math.nextafter(2.0**-64, 1), 0.0), 1.0, 1.0, 1.0, 1.0),
    ((1.0, 0.0), 0.0, 1.0, 2.0, 0.5),                # pure sliding
    ((0.0, 0.0), 3.0, 0.1, 2.0, 0.5),                # pure pivoting
]


@pytest.mark.parametrize("law", ["exact", "pade"])
@pytest.mark.parametrize("case", CONTACT_CASES, ids=[str(i) for i in range(len(CONTACT_CASES))])
def test_contact_friction_huge_and_tiny_k(case, law):
    v, w, e, N, f = case
    force, mom = cn.contact_friction(list(v), w, e, N, f, law=law)
    fwant, mwant = _expected(v, w, e, N, f, law)
    assert all(_close(a, b) for a, b in zip(force, fwant)), (force, [mp.nstr(x, 17) for x in fwant])
    assert _close(mom, mwant), (mom, mp.nstr(mwant, 17))


@pytest.mark.parametrize("law", ["exact", "pade"])
def test_contact_friction_random_magnitudes(law):
    """Inputs over most of the float range (one broadcast call) against mpmath, wherever the
    results are representable."""
    rng = np.random.default_rng(11)
    n = 400
    v = rng.choice([-1, 1], (n, 2)) * 10 ** rng.uniform(-300, 300, (n, 2))
    w = rng.choice([-1, 1], n) * 10 ** rng.uniform(-300, 300, n)
    e, N, f = 10 ** rng.uniform(-150, 150, n), 10 ** rng.uniform(-150, 150, n), 10 ** rng.uniform(-3, 1, n)
    want = [_expected(v[i], w[i], e[i], N[i], f[i], law) for i in range(n)]
    ok = np.array([all(abs(x) < 1e300 for x in fw) and abs(mw) < 1e300 for fw, mw in want])
    force, mom = cn.contact_friction(v[ok], w[ok], e[ok], N[ok], f[ok], law=law)
    for j, i in enumerate(np.flatnonzero(ok)):
        fw, mw = want[i]
        assert _close(force[j, 0], fw[0]) and _close(force[j, 1], fw[1]) and _close(mom[j], mw), (
            v[i], w[i], e[i], N[i], f[i], force[j], mom[j])
    assert ok.sum() > n // 2


# ------------------------------------------------------------------ error messages --------------

BAD_INPUTS = [
    # (callable, argument name, value for that argument)
    (lambda x: cn.force(x), "k", -1.0),
    (lambda x: cn.force(x), "k", np.float64(-1.0)),
    (lambda x: cn.moment(x), "k", np.array([1.0, -2.5])),
    (lambda x: cn.friction(x), "k", np.nan),
    (lambda x: cn.moment_about_ic(x), "k", np.float64(np.nan)),
    (lambda x: cn.force_pade(x), "k", -np.inf),
    (lambda x: laws.ladder("force")[0](x), "k", np.float64(-3.0)),
    (lambda x: laws.ladder("moment")[0](x), "k", np.array([np.nan])),
    (lambda x: cn.contact_friction([1.0, 0.0], 1.0, x, 1.0, 1.0), "eps", np.float64(-1.0)),
    (lambda x: cn.contact_friction([1.0, 0.0], 1.0, 1.0, x, 1.0), "N", np.float64(-2.0)),
    (lambda x: cn.contact_friction([1.0, 0.0], 1.0, 1.0, 1.0, x), "f", np.float64(np.nan)),
    (lambda x: cn.contact_friction([1.0, 0.0], x, 1.0, 1.0, 1.0), "omega", np.float64(np.inf)),
    (lambda x: cn.stop_time(x, 1.0, 1.0), "mu", np.float64(2.0)),       # too large
    (lambda x: cn.stop_time(x, 1.0, 1.0), "mu", np.float64(-0.5)),
    (lambda x: cn.stop_time(0.05, x, 1.0), "u0", np.float64(-1.0)),
    (lambda x: cn.law(x), "tol", np.float64(1e-20)),                     # too small
    (lambda x: cn.law(x), "tol", np.float64(np.nan)),
    (lambda x: cn.stop_time_error_bound(x, 0), "mu", np.float64(0.9)),   # too large
    (lambda x: cn.slip_model(1e-3, mu_max=0.05).stop_time(x, 1.0, 1.0), "mu", np.float64(0.5)),  # too large
]


@pytest.mark.parametrize("call, arg, value", BAD_INPUTS, ids=[f"{i}-{b[1]}" for i, b in enumerate(BAD_INPUTS)])
def test_error_messages_name_the_argument_and_show_plain_numbers(call, arg, value):
    with pytest.raises(ValueError) as info:
        call(value)
    msg = str(info.value)
    assert "np." not in msg and "float64(" not in msg and "array(" not in msg, msg
    assert arg in msg, msg


def test_error_message_shows_the_offending_value():
    with pytest.raises(ValueError, match=r"k must be non-negative, got min -1\.0$"):
        cn.force(np.float64(-1.0))
    with pytest.raises(ValueError, match=r"eps must be positive, got min -1\.0$"):
        cn.contact_friction([1.0, 0.0], 1.0, np.array([-1.0, 2.0]), 1.0, 1.0)
