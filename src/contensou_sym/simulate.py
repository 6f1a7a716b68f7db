"""``contensou-sym simulate``: the rolling sphere's slip phase from (u0, v0), printed and plotted.

u = Rω_z and v (slip speed) in the velocity unit of τ = (3πNf/(2m)) t, eq. (2.6).  With
``--law pade`` the motion is the exact solution of (2.6) (:mod:`contensou_sym.numeric.sphere`); with
``--law exact`` the friction law is (1.3)/(1.5): τ* is the quadrature of
:func:`contensou_sym.similarity.law_stop_time` (mpmath) and the curve is integrated along the
orbit in the variable ln k (fixed-step RK4 on the reduced quadratures, for the picture only).
"""

from __future__ import annotations

import argparse

import numpy as np

# --- simulate (issue 5) ---


def _exact_law_curve(mu: float, u0: float, v0: float, n: int = 4000):
    """(τ, u, v) along the orbit under (1.3)/(1.5): d ln u/d ln k = α(k), dτ/d ln k = −u β(k)."""
    from .numeric import force, moment

    def rates(lk):
        kk = np.exp(lk)
        F, M = force(kk), moment(kk)
        den = 7 * F - 5 * mu**2 * kk * M
        return 5 * mu**2 * kk * M / den, 3 * np.pi * mu * kk / den

    k0 = v0 / (mu * u0)
    grid = np.linspace(np.log(k0), np.log(k0) - 40.0, n)
    h = grid[1] - grid[0]
    L, T = np.log(u0), 0.0
    out = [(0.0, u0, v0)]
    for lk in grid[:-1]:
        def f(l_, L_):
            a, b = rates(l_)
            return a, -np.exp(L_) * b
        a1, b1 = f(lk, L)
        a2, b2 = f(lk + h / 2, L + h / 2 * a1)
        a3, b3 = f(lk + h / 2, L + h / 2 * a2)
        a4, b4 = f(lk + h, L + h * a3)
        L += h * (a1 + 2 * a2 + 2 * a3 + a4) / 6
        T += h * (b1 + 2 * b2 + 2 * b3 + b4) / 6
        uu = np.exp(L)
        out.append((T, uu, mu * np.exp(lk + h) * uu))
    # below k ~ e^-40 the slip is negligible: du/dτ = −(5μ/3π) M̂(0) = −5μ/16 until u = 0
    T_end = T + 16 * np.exp(L) / (5 * mu)
    out += [(t_, np.exp(L) - 5 * mu * (t_ - T) / 16, 0.0) for t_ in np.linspace(T, T_end, 200)[1:]]
    return np.array(out).T


def main(args: argparse.Namespace) -> int:
    """Print τ* and the state at the stop; write the plot of u, v against τ to ``args.out``."""
    from .numeric import sphere as ns

    mu, u0, v0, law = args.mu, args.u0, args.v0, args.law
    try:
        tstar_pade = float(ns.stop_time(mu, u0, v0))
    except ValueError as exc:
        print(f"simulate: {exc}")
        return 2
    if law == "pade":
        tstar = tstar_pade
        taus = np.linspace(0.0, 1.05 * tstar, 801)
        u, v = ns.trajectory(mu, u0, v0, taus)
        slid = float(ns.slip_distance(mu, u0, v0, tstar))
    else:
        from .similarity import law_stop_time

        tstar = float(law_stop_time(mu, u0, v0, "exact", dps=15))
        if u0 > 0 and v0 > 0:
            taus, u, v = _exact_law_curve(mu, u0, v0)
        else:
            taus = np.linspace(0.0, tstar, 801)
            u = np.maximum(u0 - 5 * mu * taus / 16, 0) if v0 == 0 else 0 * taus
            v = np.maximum(v0 - 7 * taus / (3 * np.pi), 0) if u0 == 0 else 0 * taus
        slid = float("nan")
    print(f"law {law}: mu = {mu:g}, u0 = R omega_z(0) = {u0:g}, v0 = {v0:g}")
    print(f"  slip time tau* = {tstar:.15g}" + ("" if law == "pade" else f"   (Pade law: {tstar_pade:.15g}, "
                                                                          f"ratio exact/Pade = {tstar / tstar_pade:.6f})"))
    print("  at tau*: u = 0, v = 0 together; afterwards pure rolling with constant velocity")
    print(f"  with the slip along +x (alpha = 0): delta xdot = -2 v0/7 = {-2 * v0 / 7:.6g}, "
          f"delta (R omega_y) = +5 v0/7 = {5 * v0 / 7:.6g}")
    if law == "pade":
        print(f"  slip path of the contact point, int_0^tau* v dtau = {slid:.15g}")
    _plot(taus, u, v, tstar, mu, u0, v0, law, args.out)
    print(f"  plot written to {args.out}")
    return 0


def _plot(taus, u, v, tstar, mu, u0, v0, law, path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0), constrained_layout=True)
    ax.plot(taus, u, label=r"$u = R\omega_z$")
    ax.plot(taus, v, label=r"$v$ (slip speed)")
    ax.axvline(tstar, color="0.5", ls=":", lw=1)
    ax.annotate(r"$\tau^*$", (tstar, 0), textcoords="offset points", xytext=(3, 5), color="0.4")
    ax.set_xlabel(r"$\tau = (3\pi N f/2m)\,t$")
    ax.set_ylabel("speed")
    ax.set_title(f"rolling sphere, {law} law: $\\mu$ = {mu:g}, $u_0$ = {u0:g}, $v_0$ = {v0:g}")
    ax.set_xlim(0, 1.05 * tstar if tstar > 0 else 1)
    ax.set_ylim(bottom=0)
    ax.legend()
    fig.savefig(path, dpi=130)
    plt.close(fig)

# --- end simulate (issue 5) ---
