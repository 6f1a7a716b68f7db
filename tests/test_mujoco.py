"""contensou_sym.mujoco: the torsional coefficient (derived from MuJoCo's cones and the law), the
Hertz radius (against the Boussinesq displacement of the Hertz pressure, mpmath), the implicit
friction step (against contact_friction), and in MuJoCo (skipped without it) the ball scene's
pure-pivot and pure-slide limits and the stop time against numeric.stop_time."""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

import contensou_sym.numeric as cn
from contensou_sym import contact
from contensou_sym import mujoco as cm
from contensou_sym.symbols import N, eps, f, k

G = cm.G
R, EPS, F = 0.02, 0.001, 0.3


def _dtau_dt(f_: float) -> float:
    return 3 * math.pi * f_ * G / 2


# ------------------------------------------------------------------ torsional coefficient ------

def test_torsional_coefficient_is_derived_from_the_cones_and_the_law():
    mu3, fn, fs, w_p, w_m = sp.symbols("mu_3 f_n f_s w_p w_m", nonnegative=True)
    # elliptic cone at f_t = 0: f_s² ≤ μ_3² f_n², largest |f_s| on the boundary
    elliptic_max = sp.solve(sp.Eq(fs**2, mu3**2 * fn**2), fs)
    assert set(elliptic_max) == {mu3 * fn, -mu3 * fn}           # |f_s| ≤ μ_3 f_n
    # pyramid: f = w₊(n + μ_3 e_s) + w₋(n − μ_3 e_s), f_n = w₊ + w₋; f_s = μ_3(w₊ − w₋) ≤ μ_3 f_n
    pyramid_fs = mu3 * (w_p - w_m)
    assert sp.simplify((mu3 * (w_p + w_m) - pyramid_fs) - 2 * mu3 * w_m) == 0   # slack ≥ 0
    # the law's pure-pivot moment N f ε M(0), M(0) from the derived (1.5)
    M0 = sp.limit(contact.moment().args[0][0], k, 0)
    assert sp.simplify(M0 - 3 * sp.pi / 16) == 0
    mu3_law = sp.solve(sp.Eq(mu3 * N, N * f * eps * M0), mu3)
    assert len(mu3_law) == 1 and sp.simplify(mu3_law[0] - 3 * sp.pi * f * eps / 16) == 0
    for e_, f_ in ((1e-3, 0.3), (7.5e-5, 0.05), (0.02, 1.0)):
        expect = float(mu3_law[0].subs({f: sp.Rational(repr(f_)), eps: sp.Rational(repr(e_))}))
        assert cm.torsional_coefficient(e_, f_) == pytest.approx(expect, rel=4e-16)
        assert cm.torsional_coefficient(e_, f_, reading="diameter") == 2 * e_
    ratio = sp.nsimplify(2 / (f * M0)).subs(f, sp.Rational(3, 10))
    assert cm.pivot_moment_ratio(0.3) == pytest.approx(float(ratio), rel=4e-16)
    assert 11.3 < cm.pivot_moment_ratio(0.3) < 11.4           # "the spin stops about 11x too early"


@pytest.mark.parametrize("bad", [{"eps": 0.0}, {"eps": -1.0}, {"f": float("nan")}, {"reading": "radius"}])
def test_torsional_coefficient_rejects_bad_input(bad):
    kw = {"eps": 1e-3, "f": 0.3, **bad}
    name = next(iter(bad))
    with pytest.raises(ValueError, match=name):
        cm.torsional_coefficient(kw.pop("eps"), kw.pop("f"), **kw)


# ------------------------------------------------------------------ Hertz radius ---------------

def _boussinesq(r, a, p0, e_star):
    """Normal surface displacement at radius r < a under p = p0 sqrt(1 − ρ²/a²), in polar
    coordinates about the field point (mpmath)."""
    def inner(phi):
        L = -r * mp.cos(phi) + mp.sqrt(a * a - (r * mp.sin(phi)) ** 2)
        c = mp.cos(phi)
        return mp.quad(lambda s: p0 * mp.sqrt(max(mp.mpf(0), 1 - (r * r + s * s + 2 * r * s * c) / (a * a))),
                       [0, L])
    return 2 * mp.quad(inner, [0, mp.pi]) / (mp.pi * e_star)      # symmetric in φ ↔ −φ


def test_hertz_radius_makes_the_displacement_fit_the_ball():
    Rb, Nl, E, nu = 0.02, 2.5, 210e9, 0.3
    a = cm.hertz_radius(Rb, Nl, E, nu)
    with mp.workdps(20):
        e_star = mp.mpf(E) / (2 * (1 - mp.mpf(nu) ** 2))
        p0 = 3 * mp.mpf(Nl) / (2 * mp.pi * mp.mpf(a) ** 2)
        am = mp.mpf(a)
        for frac in (0.6,):
            r = frac * am
            gap = _boussinesq(mp.mpf(0), am, p0, e_star) - _boussinesq(r, am, p0, e_star)
            assert float(gap * 2 * Rb / r**2) == pytest.approx(1.0, rel=1e-12)
    # two materials: 1/E* adds up
    a2 = cm.hertz_radius(Rb, Nl, E, nu, E2=70e9, nu2=0.33)
    es = 1 / ((1 - nu**2) / E + (1 - 0.33**2) / 70e9)
    assert a2 == pytest.approx((3 * Nl * Rb / (4 * es)) ** (1 / 3), rel=1e-15)
    with pytest.raises(ValueError, match="nu"):
        cm.hertz_radius(Rb, Nl, E, 0.7)


# ------------------------------------------------------------------ the implicit step ----------

@pytest.mark.parametrize("law", ["exact", "pade"])
@pytest.mark.parametrize("s, w", [(0.3, 100.0), (1e-4, 100.0), (0.3, 1.0), (0.02, 5.0)])
def test_implicit_step_is_backward_euler_on_contact_friction(law, s, w):
    Nl, h, a, b = 2.56, 0.002, 3.5 / 0.26, 2.5 / (0.26 * R * R)
    P, Q = h * a * Nl * F, h * b * Nl * F * EPS
    sp_, wp, Fe, Me, _ = cm.implicit_step(s, w, P, Q, EPS, law)
    assert sp_ > 0 and wp > 0
    assert sp_ == pytest.approx(s - P * Fe, rel=1e-12, abs=1e-300)
    assert wp == pytest.approx(w - Q * Me, rel=1e-12)
    fv, mom = cn.contact_friction(np.array([sp_, 0.0]), wp, EPS, Nl, F, law=law, at_rest="zero")
    assert -fv[0] / (Nl * F) == pytest.approx(Fe, rel=1e-11)       # k⁺ found to 1e-12
    assert -float(mom) / (Nl * F * EPS) == pytest.approx(Me, rel=1e-11)
    assert float(cn.friction(sp_ / (EPS * wp))[0]) == pytest.approx(Fe, rel=1e-11) if law == "exact" else True


def _mp_implicit_step(s, w, P, Q, e):
    """(k⁺, F, M) of the backward-Euler step at 30 digits, or None if the contact sticks: bisection
    in z = ln k on the sign of ε k w⁺ − s⁺ where s⁺, w⁺ > 0 (− where only w⁺ ≤ 0, + where only
    s⁺ ≤ 0), F and M from the derived closed forms (1.3), (1.5) in mpmath."""
    from contensou_sym.derive.closed_forms import law_value

    with mp.workdps(30):
        s, w, P, Q, e = (mp.mpf(x) for x in (s, w, P, Q, e))

        def side(z):
            k = mp.exp(z)
            F, M = law_value("force", k, 30), law_value("moment", k, 30)
            sp_, wp = s - P * F, w - Q * M
            if sp_ <= 0 and wp <= 0:
                return None, k, F, M
            if wp <= 0:
                return -1, k, F, M
            if sp_ <= 0:
                return 1, k, F, M
            return (1 if e * k * wp - sp_ > 0 else -1), k, F, M

        lo, hi = mp.mpf(-60), mp.mpf(60)
        for _ in range(60):                       # 120 · 2^-60 ≈ 1e-16 in z
            mid = (lo + hi) / 2
            sign, k, F, M = side(mid)
            if sign is None:
                return None
            lo, hi = (mid, hi) if sign < 0 else (lo, mid)
        sign, k, F, M = side((lo + hi) / 2)
        return None if s - P * F <= 0 or w - Q * M <= 0 else (k, F, M)


def test_implicit_step_against_a_30_digit_solution():
    rng = np.random.default_rng(5)
    sticks = 0
    for _ in range(24):
        s, w = 10 ** rng.uniform(-6, 1), 10 ** rng.uniform(-3, 3)
        P, Q, e = 10 ** rng.uniform(-4, 1), 10 ** rng.uniform(-4, 2), 10 ** rng.uniform(-4, -2)
        sp_, wp, Fe, Me, z = cm.implicit_step(s, w, P, Q, e)
        ref = _mp_implicit_step(s, w, P, Q, e)
        if ref is None:
            sticks += 1
            assert (sp_, wp, Fe, Me) == (0.0, 0.0, s / P, w / Q)
            continue
        k, F, M = ref
        assert math.exp(z) == pytest.approx(float(k), rel=1e-11)
        assert Fe == pytest.approx(float(F), rel=1e-11) and Me == pytest.approx(float(M), rel=1e-11)
    assert 0 < sticks < 24


def test_implicit_step_sticks_inside_the_rest_set():
    sp_, wp, Fe, Me, _ = cm.implicit_step(1e-6, 1e-4, 1.0, 1.0, EPS)
    assert (sp_, wp) == (0.0, 0.0) and Fe == 1e-6 and Me == 1e-4
    assert Me <= float(cn.moment(Fe)) or Me <= 3 * math.pi / 16


def test_the_package_does_not_import_mujoco():
    import subprocess
    import sys

    code = ("import sys, contensou_sym, contensou_sym.numeric, contensou_sym.cli, contensou_sym.mujoco; "
            "contensou_sym.mujoco.torsional_coefficient(1e-3, 0.3); "
            "sys.exit(1 if 'mujoco' in sys.modules else 0)")
    assert subprocess.run([sys.executable, "-c", code], env={**__import__("os").environ}).returncode == 0


def test_cli_without_mujoco_fails_with_one_line(monkeypatch, capsys):
    import sys

    from contensou_sym import cli

    monkeypatch.setitem(sys.modules, "mujoco", None)     # import mujoco now raises ImportError
    assert cli.main(["mujoco"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "contensou-sym[mujoco]" in err[0]


# ------------------------------------------------------------------ in MuJoCo ------------------

mujoco = pytest.importorskip("mujoco", reason="MuJoCo not installed (pip install 'contensou-sym[mujoco]')")


def test_scene_stop_time_agrees_with_numeric_stop_time():
    spin, slip = 20.0, 0.1
    t_star = float(cn.stop_time(EPS / R, R * spin, slip, law="exact")) / _dtau_dt(F)
    r = cm.ball_scene(R, EPS, F, spin, slip, "exact")          # default step 2 ms, default solref
    assert r.spin_stop_time == pytest.approx(t_star, rel=0.01)
    assert r.spin_stop_time < t_star                           # the threshold comes before τ*
    pk = cm.package_solution(R, EPS, F, spin, slip)
    assert r.spin_stop_time == pytest.approx(pk.spin_stop_time, rel=1e-3)
    assert r.final_velocity == pytest.approx(pk.final_velocity, rel=0.01)   # lever arm R − δ/2


def test_pure_pivot_limit():
    spin = 20.0
    t_star = float(cn.stop_time(EPS / R, R * spin, 0.0)) / _dtau_dt(F)   # 16u0/(5μ) → t
    expect = t_star * (1 - cm.STOP_FRACTION)                               # M(0) constant: linear decay
    law = cm.ball_scene(R, EPS, F, spin, 0.0, "exact")
    assert law.slip_stop_time == 0.0
    assert law.spin_stop_time == pytest.approx(expect, rel=1e-3)
    # MuJoCo's own condim-4 friction with the derived coefficient, once its cone saturates
    native = cm.ball_scene(R, EPS, F, spin, 0.0, "native", condim=4, solver="tight")
    assert native.spin_stop_time == pytest.approx(expect, rel=0.01)
    diam = cm.ball_scene(R, EPS, F, spin, 0.0, "native", condim=4, solver="tight", torsion="diameter")
    assert diam.spin_stop_time * cm.pivot_moment_ratio(F) == pytest.approx(expect, rel=0.02)


def test_pure_slide_limit():
    slip = 2.0
    t_star = float(cn.stop_time(EPS / R, 0.0, slip)) / _dtau_dt(F)        # 3πv0/7 → 2v0/(7fg)
    assert t_star == pytest.approx(2 * slip / (7 * F * G), rel=1e-15)
    r = cm.ball_scene(R, EPS, F, 0.0, slip, "exact", solver="tight", timestep=0.0005)
    assert r.spin_stop_time == 0.0
    assert r.slip_stop_time == pytest.approx(t_star * (1 - cm.STOP_FRACTION), rel=0.005)
    assert r.final_velocity == pytest.approx(5 * slip / 7, rel=1e-3)


def test_ball_scene_rejects_bad_input():
    with pytest.raises(ValueError, match="spin"):
        cm.ball_scene(R, EPS, F, -1.0, 0.1)
    with pytest.raises(ValueError, match="condim"):
        cm.ball_scene(R, EPS, F, 1.0, 0.1, "native", condim=5)
    with pytest.raises(ValueError, match="law"):
        cm.ball_scene(R, EPS, F, 1.0, 0.1, "coulomb")


def test_cli_bad_number_exits_2(capsys):
    from contensou_sym import cli

    assert cli.main(["mujoco", "--R", "-1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "R must be positive" in err[0]


def test_a_rational_law_drives_the_contact_too():
    lw = cn.law(1e-3)
    spin, slip = 20.0, 0.1
    r = cm.ball_scene(R, EPS, F, spin, slip, lw)
    exact = cm.ball_scene(R, EPS, F, spin, slip, "exact")
    assert r.spin_stop_time == pytest.approx(exact.spin_stop_time, rel=2e-3)
    assert r.slip_stop_time == pytest.approx(exact.slip_stop_time, rel=2e-2)
