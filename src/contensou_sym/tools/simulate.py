"""``contensou-sym simulate``: the rolling sphere's slip phase from (u0, v0), printed and plotted.

u = Rω_z and v (slip speed) in the velocity unit of τ = (3πNf/(2m)) t, eq. (2.6).  Both laws run
the float64 solution of :mod:`contensou_sym.numeric.sphere`: ``--law exact`` (the default) the
similarity quadrature under (1.3)/(1.5), ``--law pade`` the closed form under (1.4)/(1.6).  With
``--tol`` the slip model a scene with this μ needs for that tolerance on τ* is printed
(:func:`contensou_sym.numeric.slip_model`).
"""

from __future__ import annotations

import argparse
import sys



def main(args: argparse.Namespace) -> int:
    """Print τ*, the other law's τ*, the slip path and the slip model; plot u, v against τ."""
    import contensou_sym.numeric as cn

    mu, u0, v0, law = args.mu, args.u0, args.v0, args.law
    other = "pade" if law == "exact" else "exact"
    try:
        tstar = float(cn.stop_time(mu, u0, v0, law=law))
        tstar_other = float(cn.stop_time(mu, u0, v0, law=other))
        model = cn.slip_model(args.tol, mu_max=mu) if args.tol is not None else None
    except ValueError as exc:  # μ, u0, v0 or --tol outside the domain: like an argparse error
        print(f"contensou-sym simulate: error: {exc}", file=sys.stderr)
        return 2
    slid = float(cn.slip_distance(mu, u0, v0, tstar, law=law))
    print(f"law {law}: mu = {mu:g}, u0 = R omega_z(0) = {u0:g}, v0 = {v0:g}")
    print(f"  slip time tau* = {tstar:.15g}   ({other} law: {tstar_other:.15g}, "
          f"ratio {law}/{other} = {tstar / tstar_other if tstar_other else float('nan'):.6f})")
    print("  at tau*: u = 0, v = 0 together; afterwards pure rolling with constant velocity")
    print(f"  with the slip along +x (alpha = 0): delta xdot = -2 v0/7 = {-2 * v0 / 7:.6g}, "
          f"delta (R omega_y) = +5 v0/7 = {5 * v0 / 7:.6g}")
    print(f"  slip path of the contact point, int_0^tau* v dtau = {slid:.15g}")
    if model is not None:
        approx = float(model.stop_time(mu, u0, v0))
        print(f"  slip model for tol = {args.tol:g} at mu <= {mu:g}: {model.name} "
              f"(max error {model.max_error:.2g}, cost {model.cost} operations; "
              f"its tau* = {approx:.15g}, error here {abs(approx / float(cn.stop_time(mu, u0, v0)) - 1):.2g})")
    from ..teach.plots import sphere_history

    sphere_history(args.out, mu, u0, v0, law)
    print(f"  plot written to {args.out}")
    return 0
