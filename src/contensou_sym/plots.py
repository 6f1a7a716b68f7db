"""``contensou-sym plot``: the paper's figures from the derived results (Matplotlib, Agg backend).

* Fig. 4: the phase portrait of (2.6) in the (u, v) plane, orbits from the exact solution
  (:func:`contensou_sym.numeric.sphere.orbit`), drawn for u of both signs (the system is odd in u).
* Fig. 2: the friction law (1.3)–(1.6).
"""

from __future__ import annotations

import argparse
import os

import numpy as np


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


# --- Fig. 2 ---



# --- Fig. 4 ---

def fig4_phase_portrait(path: str, mus=(0.6, 0.2)) -> str:
    """Integral curves dv/du of (2.6) for several μ: v = v_0 (q/q_0)^(n_q)((a+bq)/(a+bq_0))^(n_b), u = v/q.

    Starting points on the top and the sides of the box |u| ≤ 1, 0 ≤ v ≤ 1; every orbit ends at the
    origin tangent to the u axis (v ~ u^(14/(5μ²))), the axes themselves are orbits.
    """
    from .numeric import sphere as ns

    plt = _pyplot()
    fig, axes = plt.subplots(1, len(mus), figsize=(5.2 * len(mus), 4.2), constrained_layout=True)
    for ax, mu in zip(np.atleast_1d(axes), mus):
        starts = [(x, 1.0) for x in np.linspace(0.05, 1, 10)] + [(1.0, y) for y in np.linspace(0.1, 0.9, 7)]
        for u0, v0 in starts:
            q = (v0 / u0) * np.logspace(0, -16, 800)
            u, v = ns.orbit(mu, u0, v0, q)
            for sign in (1, -1):
                ax.plot(sign * np.append(u, 0), np.append(v, 0), color="C0", lw=0.9)
            j = len(q) // 12  # direction of motion: q decreases in time
            ax.annotate("", xy=(u[j + 1], v[j + 1]), xytext=(u[j], v[j]),
                        arrowprops=dict(arrowstyle="->", color="C0", lw=0.9))
        ax.plot([0, 0], [0, 1], color="C1", lw=1.2)
        ax.plot([-1, 1], [0, 0], color="C1", lw=1.2)
        ax.set_xlim(-1.05, 1.05)
        ax.set_ylim(0, 1.05)
        ax.set_xlabel(r"$u = R\omega_z$")
        ax.set_ylabel(r"$v$")
        ax.set_title(f"Fig. 4: integral curves of (2.6), $\\mu$ = {mu:g}")
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path



def main(args: argparse.Namespace) -> int:
    """Write the figures to ``args.out``."""
    os.makedirs(args.out, exist_ok=True)
    written = [fig4_phase_portrait(os.path.join(args.out, "fig4_phase_portrait.png"))]
    fig2 = globals().get("fig2_friction_law")
    if fig2 is not None:
        written.append(fig2(os.path.join(args.out, "fig2_friction_law.png")))
    for w in written:
        print(f"wrote {w}")
    return 0
