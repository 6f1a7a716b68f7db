"""Accuracy of the float64 uniform-pressure law and of the disk's terminal ratio, against mpmath.

Run on demand: ``PYTHONPATH=src python benchmarks/bench_uniform_accuracy.py`` (about a minute).
The exact values are the closed forms of ``contact.*(pressure="uniform")`` in mpmath at 60 digits
(their exact series for k < 1e-6 and k > 1e6, where the closed forms cancel), and
``uniform.disk_terminal_ratio`` at 30 digits; the disk's motion (``numeric.disk_motion``)
against ``uniform.disk_motion_reference`` (tanh-sinh in k, mpmath at 30 digits); the two-point
Padé fits' max relative errors (``uniform.pade_fits``) and the annulus terminal ratios.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np
import sympy as sp

from contensou_sym import bench_baselines as bb
from contensou_sym import uniform
from contensou_sym import numeric
from contensou_sym.numeric import uniform as nu
from contensou_sym.symbols import k, w_inf

NAMES = ("force", "moment", "moment_about_ic")


def law_ulps(ks: np.ndarray) -> dict:
    exact_law = {n: uniform.mpmath_law(n) for n in NAMES}
    at_zero = {n: sp.lambdify(k, uniform.series_at_zero(n, 8), "mpmath") for n in NAMES}
    at_inf = {n: sp.lambdify(w_inf, uniform.series_at_infinity(n, 8), "mpmath") for n in NAMES}
    out = {}
    for n in NAMES:
        got = getattr(nu, n)(ks)
        worst = (0.0, 0.0)
        with mp.workdps(60):
            for kk, g in zip(ks, got):
                x = mp.mpf(float(kk))
                ex = at_zero[n](x) if x < mp.mpf("1e-6") else at_inf[n](1 / x) if x > mp.mpf("1e6") else exact_law[n](x)
                exf = float(ex)
                if exf == 0 or not np.isfinite(exf):
                    continue
                e = float(abs(mp.mpf(float(g)) - ex) / np.spacing(abs(exf)))
                worst = max(worst, (e, float(kk)))
        out[n] = worst
    return out


def main() -> None:
    rng = np.random.default_rng(11)
    wide = np.concatenate([np.geomspace(1e-300, 1e300, 300), rng.uniform(0, 3, 400),
                           1 + np.geomspace(1e-16, 1e-1, 60), 1 - np.geomspace(1e-16, 1e-1, 60)])
    dense = rng.uniform(0.6, 1.5, 2500)
    for label, ks in (("wide sweep", wide), ("dense on [0.6, 1.5]", dense)):
        for n, (e, kk) in law_ulps(ks).items():
            print(f"{label:22s} {n:16s} max {e:5.2f} ulp at k = {kk!r}")
    worst = 0.0
    with mp.workdps(40):
        for kap in (0.25 + 1e-12, 0.25 + 1e-8, 0.2501, 0.26, 0.3, 0.4, 0.5, 0.6, 0.66, 0.6666,
                    2 / 3 - 1e-8, 2 / 3 - 1e-12):
            exact = uniform.disk_terminal_ratio(kap, dps=30)
            rel = float(abs(mp.mpf(numeric.disk_terminal_ratio(kap)) / exact - 1))
            worst = max(worst, rel)
            print(f"kappa2 = {kap!r:22s} k* = {mp.nstr(exact, 20):>26s}  float64 relative error {rel:.1e}")
    print(f"terminal ratio: max relative error {worst:.1e}")
    speed()
    motion()
    for (name, n), rows in uniform.pade_fits(3).items():
        for a, law, err, at in rows:
            print(f"pade {name:7s} n={n} a={a}: max rel error {err:.4g} at k = {at:.4g}   {law}")
    for beta in ("0", "0.1", "0.25", "0.5", "0.75", "0.9", "0.99"):
        print(f"annulus beta = {beta:5s} kappa2 = (1 + beta^2)/2: k* = {mp.nstr(uniform.annulus_terminal_ratio(beta, dps=20), 15)}")


def speed() -> None:
    """Speed of the float64 law as ratios to both baselines (np.arcsin on the same 10^5 points / 3,
    the reference loop on 10^5 values), best of 5."""
    import time

    def best(f, x):
        out = []
        for _ in range(5):
            t0 = time.perf_counter()
            f(x)
            out.append(time.perf_counter() - t0)
        return min(out)

    rng = np.random.default_rng(3)
    print(bb.machine_sentence())
    for label, x in (("[0, 3]", rng.uniform(0, 3, 100000)), ("[0.85, 1.2]", rng.uniform(0.85, 1.2, 100000))):
        base = {nm: best(lambda _, f=f: f(), x) / x.size * 1e9
                for nm, f in bb.baseline_functions(x.size, x / 3).items()}
        f, fm = (best(fn, x) / x.size * 1e9 for fn in (nu.force, nu.friction))
        print(f"speed on {label} (np.arcsin {base['np.arcsin']:.3g}, reference loop "
              f"{base.get('reference loop', float('nan')):.3g} ns/value, best of 5): force {f:.3g} ns/value = "
              "{:.0f}x np.arcsin, {:.0f}x the reference loop; ".format(*bb.ratios(f, base))
              + f"friction (F, M) {fm:.3g} ns/value = " + "{:.0f}x np.arcsin, {:.0f}x the reference loop".format(
                  *bb.ratios(fm, base)))


def motion() -> None:
    """Stop time (interior k*) and the state at s*/4, s*/2 (as the reference's time to the computed k)."""
    worst_stop, worst_state = 0.0, 0.0
    cases = [("uniform", 0.5, 1.0), ("uniform", 0.3, 0.02), ("uniform", 0.6, 50.0), ("hertz", 0.4, 5.0),
             ("hertz", 0.25, 0.1), ("uniform", 0.26, 1.0), ("uniform", 0.66, 1.0)]
    for pressure, kap, k0 in cases:
        s_ref, _ = uniform.disk_motion_reference(kap, k0, None, pressure, dps=30, level=5)
        full = numeric.disk_motion(kap, k0, 1.0, pressure=pressure)
        rel = float(abs(mp.mpf(full.stop_time) / s_ref - 1))
        worst_stop = max(worst_stop, rel)
        times = np.array([0.25, 0.5]) * full.stop_time
        got = numeric.disk_motion(kap, k0, 1.0, times, pressure=pressure)
        for t, v, w in zip(times, got.v, got.omega):
            s_k, u_k = uniform.disk_motion_reference(kap, k0, float(v / w), pressure, dps=30, level=5)
            worst_state = max(worst_state, float(abs(s_k - t) / full.stop_time), float(abs(u_k - w)))
        print(f"disk {pressure:7s} kappa2 = {kap:<5} k0 = {k0:<5}: stop time {full.stop_time!r}, relative error {rel:.1e}")
    print(f"disk motion: stop time max relative error {worst_stop:.1e}; state max error {worst_state:.1e}")


if __name__ == "__main__":
    main()
