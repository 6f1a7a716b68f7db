"""``contensou-sym plot``: the paper's figures and the package's charts from the derived code.

Every figure is a function ``name(path) -> path`` of :data:`FIGURES` that draws from the float64
code of :mod:`contensou_sym.numeric` (itself generated from the derivation and checked against
mpmath) with Matplotlib's Agg backend.  SVG output is byte-for-byte reproducible (fixed hash
salt, no date), so the report built from these figures is deterministic; PNG is written when the
path ends in ``.png``.  Costs on the charts are the deterministic operation counts of
:mod:`contensou_sym.numeric.cost`, never timings (those are in ``benchmarks/``).
"""

from __future__ import annotations

import argparse
import contextlib
import os
from typing import Callable

import numpy as np
from ..base.args import choice

__all__ = ["FIGURES", "draw"]

FIGURES: dict[str, Callable[[str], str]] = {}


def _figure(func: Callable[[str], str]) -> Callable[[str], str]:
    FIGURES[func.__name__] = func
    return func


@contextlib.contextmanager
def _canvas(path: str, *args, **kwargs):
    """A Matplotlib figure saved to ``path`` on exit (reproducible SVG: fixed salt, no date)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with plt.rc_context({"svg.hashsalt": "contensou-sym", "svg.fonttype": "path", "font.size": 9}):
        fig, axes = plt.subplots(*args, constrained_layout=True, **kwargs)
        yield fig, axes
        meta = {"Date": None} if path.endswith(".svg") else {"Software": None}
        fig.savefig(path, dpi=110, metadata=meta)
    plt.close(fig)


def draw(name: str, path: str) -> str:
    """Draw the figure ``name`` of :data:`FIGURES` to ``path``.

    >>> import os, tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = draw("fig2_friction_law", os.path.join(folder, "fig2.svg"))
    ...     with open(path, encoding="utf-8") as fh:
    ...         print(fh.readline().strip())
    <?xml version="1.0" encoding="utf-8" standalone="no"?>
    >>> draw("fig1", "fig1.svg")
    Traceback (most recent call last):
        ...
    ValueError: name must be one of 'fig2_friction_law', ..., got 'fig1'
    """
    return FIGURES[choice("name", name, sorted(FIGURES))](path)


@_figure
def fig2_friction_law(path: str) -> str:
    """Fig. 2: F, M and M_h against k, the exact law (1.3), (1.5) and the fits (1.4), (1.6);
    beneath, the fits' relative errors."""
    from .. import numeric as cn

    k = np.linspace(0, 4, 801)
    kl = np.logspace(-3, 3, 1201)
    with _canvas(path, 2, 1, figsize=(6.4, 7.0), height_ratios=[1.3, 1]) as (fig, (top, bottom)):
        top.plot(k, cn.force(k), "C0-", label="F/(Nf), exact (1.3)")
        top.plot(k, cn.force_pade(k), "C0--", label="(1.4)")
        top.plot(k, cn.moment(k), "C1-", label="M/(Nfε), exact (1.5)")
        top.plot(k, cn.moment_pade(k), "C1--", label="(1.6)")
        top.plot(k, cn.moment_about_ic(k), "C2-", label="M_h/(Nfε) about I")
        top.axvline(1, color="0.7", lw=0.6)
        top.set_xlim(0, 4)
        top.set_ylim(0, 1.6)
        top.set_xlabel("k = v/(ε|ω|)")
        top.set_title("Fig. 2: the friction law and its fractional-linear fits")
        top.legend(fontsize=7)
        bottom.semilogx(kl, cn.force_pade(kl) / cn.force(kl) - 1, "C0--", label="(1.4)/(1.3) − 1")
        bottom.semilogx(kl, cn.moment_pade(kl) / cn.moment(kl) - 1, "C1--", label="(1.6)/(1.5) − 1")
        bottom.axhline(0, color="0.5", lw=0.6)
        bottom.axvline(1, color="0.7", lw=0.6)
        bottom.set_xlabel("k")
        bottom.set_ylabel("relative error of the fit")
        bottom.legend(fontsize=7)
    return path


@_figure
def fig4_phase_portrait(path: str, mus=(0.6, 0.2)) -> str:
    """Fig. 4: integral curves of (2.6) in the (u, v) plane, from the exact orbits
    $v = v_0*(q/q_0)**n_q*((a + b*q)/(a + b*q_0))**n_b$, u = v/q; every orbit ends at the origin."""
    from ..numeric import sphere as ns

    with _canvas(path, 1, len(mus), figsize=(4.6 * len(mus), 3.8)) as (fig, axes):
        for ax, mu in zip(np.atleast_1d(axes), mus):
            starts = [(x, 1.0) for x in np.linspace(0.05, 1, 10)] + [(1.0, y) for y in np.linspace(0.1, 0.9, 7)]
            for u0, v0 in starts:
                q = (v0 / u0) * np.logspace(0, -16, 400)
                u, v = ns.orbit(mu, u0, v0, q)
                for sign in (1, -1):
                    ax.plot(sign * np.append(u, 0), np.append(v, 0), color="C0", lw=0.8)
                j = len(q) // 12  # direction of motion: q decreases in time
                ax.annotate("", xy=(u[j + 1], v[j + 1]), xytext=(u[j], v[j]),
                            arrowprops=dict(arrowstyle="->", color="C0", lw=0.8))
            ax.plot([0, 0], [0, 1], color="C1", lw=1.2)
            ax.plot([-1, 1], [0, 0], color="C1", lw=1.2)
            ax.set_xlim(-1.05, 1.05)
            ax.set_ylim(0, 1.05)
            ax.set_xlabel("u = Rω_z")
            ax.set_ylabel("v")
            ax.set_title(f"Fig. 4: integral curves of (2.6), μ = {mu:g}")
    return path


_FAMILIES = (("pade", "--", "C1", "two-point Padé [n/n]"), ("minimax", "-", "C0", "minimax [n/n]"),
             ("split", "-", "C2", "split: exact on k ≤ 1, polynomial in √(1 − 1/k²) beyond"))


def _family(law) -> str:
    return law.key.split(":")[1]


@_figure
def ladder_errors(path: str) -> str:
    """The ladder of friction laws: relative error of each law against the exact law, for F and
    M: the rational laws (Padé and minimax, n = 1…7) and the split laws (degree 6…23)."""
    from .. import numeric as cn
    from ..numeric import laws

    k = np.logspace(-3, 3, 1501)
    with _canvas(path, 2, 1, figsize=(6.4, 7.0), sharex=True) as (fig, axes):
        for ax, q, exact in ((axes[0], "force", cn.force), (axes[1], "moment", cn.moment)):
            ref = exact(k)
            rungs = laws.ladder(q) + laws.split_ladder(q)
            for fam, style, colour, label in _FAMILIES:
                mine = [r for r in rungs if _family(r) == fam]
                for i, r in enumerate(mine):
                    ax.loglog(k, np.maximum(np.abs(r(k) / ref - 1), 1e-17), style, lw=0.8, color=colour,
                              alpha=0.35 + 0.65 * (i + 1) / len(mine), label=label if i == 0 else None)
            ax.set_ylim(1e-17, 1)
            ax.axvline(1, color="0.7", lw=0.6)
            ax.set_ylabel(f"|{'F' if q == 'force' else 'M'}_law / {'F' if q == 'force' else 'M'} − 1|")
            ax.set_title(f"{q}: the ladder of friction laws")
            ax.legend(fontsize=7)
        axes[1].set_xlabel("k")
    return path


@_figure
def law_cost_error(path: str) -> str:
    """Cost against certified max relative error of the friction-law methods: the rational
    ladder, the split ladder and the exact law (cost: the deterministic operation count per value)."""
    from ..numeric import laws

    with _canvas(path, 1, 1, figsize=(6.4, 4.6)) as (fig, ax):
        for q, marker in (("force", "o"), ("moment", "s")):
            rungs = laws.ladder(q) + laws.split_ladder(q)
            for fam, _style, colour, label in _FAMILIES:
                rs = [r for r in rungs if _family(r) == fam]
                ax.semilogy([r.cost for r in rs], [r.max_error for r in rs], marker, color=colour,
                            mfc="none" if q == "moment" else colour, label=f"{q}, {fam}")
            ax.semilogy([laws.exact_cost(q)], [laws.EXACT_MAX_REL], marker, color="k", mfc="none" if q == "moment" else "k",
                        label=f"{q}, exact law (float64 bound)")
        ax.set_xlabel("operations per value (+ − × = 1, ÷ √ = 4, atan = 20)")
        ax.set_ylabel("certified max relative error on [0, ∞)")
        ax.set_title("Friction-law methods: cost against error")
        ax.legend(fontsize=7, ncol=2)
    return path


@_figure
def ode_solvers(path: str, mu: float = 0.3) -> str:
    """General-purpose ODE solvers on (2.6) under the Padé law against its closed-form solution:
    error of (u, v) at τ*/2 against the number of right-hand-side evaluations."""
    import sympy as sp
    from scipy.integrate import solve_ivp

    from .. import numeric as cn
    from ..derive import similarity
    from ..derive.symbols import mu as mu_sym, up, v as v_sym

    u0, v0 = 1.0, 1.0
    t_half = float(cn.stop_time(mu, u0, v0, law="pade")) / 2  # u > 0 on [0, τ*/2]
    exact = np.array(cn.trajectory(mu, u0, v0, t_half, law="pade"), dtype=float)
    rates = sp.lambdify((up, v_sym), [r.subs(mu_sym, mu) for r in similarity.planar_rates()], "numpy")
    count = [0]

    def rhs(t, y):
        count[0] += 1
        return rates(*y)

    with _canvas(path, 1, 1, figsize=(6.4, 4.4)) as (fig, ax):
        for method in ("RK45", "DOP853", "Radau", "LSODA"):
            pts = []
            for rtol in 10.0 ** -np.arange(3, 13):
                count[0] = 0
                sol = solve_ivp(rhs, (0, t_half), [u0, v0], method=method, rtol=rtol, atol=rtol * 1e-3)
                pts.append((count[0], max(float(np.max(np.abs(sol.y[:, -1] - exact) / np.abs(exact))), 1e-17)))
            ax.loglog(*zip(*pts), "o-", ms=3, label=method)
        ax.axhline(2.2e-16, color="0.5", ls=":", lw=0.8)
        ax.set_xlabel("right-hand-side evaluations")
        ax.set_ylabel("max relative error of (u, v) at τ*/2")
        ax.set_title(f"(2.6), Padé law, μ = {mu:g}: solve_ivp against the closed form")
        ax.legend(fontsize=7)
    return path


@_figure
def stop_time_orders(path: str) -> str:
    """τ* against μ (k₀ = 1) and the relative error of the small-μ expansion of each order n,
    which falls like $mu**(2*n + 2)$: orders 0, 1, 2 under the Padé law, 0 and 1 under the exact law."""
    from .. import numeric as cn

    mu = np.logspace(-2.5, 0, 60)
    u0, v0 = 1.0, mu  # k0 = v0/(mu u0) = 1
    with _canvas(path, 1, 2, figsize=(9.0, 3.8)) as (fig, (left, right)):
        for law, style, orders in (("pade", "-", (0, 1, 2)), ("exact", "--", (0, 1))):
            exact = cn.stop_time(mu, u0, v0, law=law)
            left.loglog(mu, exact, "k" + style, label=f"τ*, {law} law")
            for n in orders:
                err = np.abs(cn.stop_time_asymptotic(mu, u0, v0, order=n, law=law) / exact - 1)
                right.loglog(mu, np.maximum(err, 1e-17), f"C{n}{style}", label=f"order {n}, {law} law")
        for n in (0, 1, 2):
            right.loglog(mu, 0.3 * 10.0 ** (-3 * n) * mu ** (2 * n + 2), f"C{n}:", lw=0.8, label=f"∝ μ^{2 * n + 2}")
        left.loglog(mu, 16 / (5 * mu), "C0:", lw=0.8, label="16/(5μ)")
        left.set_xlabel("μ = ε/R")
        left.set_ylabel("τ* (u₀ = 1, k₀ = 1)")
        left.legend(fontsize=7)
        right.set_ylim(1e-17, 1)
        right.set_xlabel("μ")
        right.set_ylabel("relative error of the expansion")
        right.legend(fontsize=6, ncol=2)
    return path


@_figure
def sphere_history(path: str, mu: float = 0.2, u0: float = 1.0, v0: float = 0.5, law: str = "exact") -> str:
    """One sphere's slip phase: the pivoting speed u = Rω_z and the slip speed v against τ
    (both vanish together at τ*; afterwards it rolls)."""
    from .. import numeric as cn

    tstar = float(cn.stop_time(mu, u0, v0, law=law))
    taus = np.linspace(0.0, 1.05 * tstar, 801)
    u, v = cn.trajectory(mu, u0, v0, taus, law=law)
    with _canvas(path, 1, 1, figsize=(6.4, 4.0)) as (fig, ax):
        ax.plot(taus, u, label="u = Rω_z (pivoting)")
        ax.plot(taus, v, label="v (slip speed)")
        ax.axvline(tstar, color="0.5", ls=":", lw=1)
        ax.annotate("τ*", (tstar, 0), textcoords="offset points", xytext=(3, 5), color="0.4")
        ax.set_xlabel("τ = (3πNf/2m) t")
        ax.set_ylabel("speed")
        ax.set_title(f"rolling sphere, {law} law: μ = {mu:g}, u₀ = {u0:g}, v₀ = {v0:g}")
        ax.set_xlim(0, 1.05 * tstar if tstar > 0 else 1)
        ax.set_ylim(bottom=0)
        ax.legend()
    return path


def main(args: argparse.Namespace) -> int:
    """Draw the figures (all, or ``args.only``) into ``args.out`` and say what was written."""
    names = [args.only] if getattr(args, "only", None) else list(FIGURES)
    os.makedirs(args.out, exist_ok=True)
    for name in names:
        print(f"wrote {draw(name, os.path.join(args.out, f'{name}.{args.format}'))}", flush=True)
    return 0
