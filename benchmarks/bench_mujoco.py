"""The law inside MuJoCo: accuracy against the time step, and the cost per step against MuJoCo's own.

    PYTHONPATH=src .venv/bin/python benchmarks/bench_mujoco.py [--quick] [--out benchmarks/figures]

Scene: the ball of ``contensou_sym.mujoco.ball_scene`` (R = 20 mm, ε = 1 mm, f = 0.3, spin
100 rad/s, slip 0.3 m/s).  Yardstick: the package's float64 exact solution
(``mujoco.package_solution``, from ``numeric.trajectory``/``motion``; τ* = ``numeric.stop_time``).

a. Step study: MuJoCo driven by the exact law at h = 4, 2, 1, 0.5, 0.25 ms, default solref
   (0.02 1) and tightened (0.004 1 or 2h, whichever is larger; impratio 10), and at 2 ms with 8
   friction sub-steps; relative error of the spin-stop time, the slip-stop time and the final
   rolling speed.  MuJoCo's own condim-4 elliptic friction (coefficient from
   ``torsional_coefficient``) at the same steps for contrast.
b. Cost per step: the law-driven step (``LawContacts.step``: ``mj_step1``, the compiled law,
   ``mj_step2``) and the native condim-4 step (``mj_step``) on the same scene
   state, interleaved rounds, fastest of each; ratio to native in the same run, and to the two
   baselines of ``contensou_sym.bench_baselines`` (ns per value on 8192 values, timed in the same
   rounds): a step's time over one baseline value's.

Writes ``mujoco.md`` and ``mujoco_step_study.png``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from contensou_sym import bench_baselines as bb
from contensou_sym import mujoco as cm

SCENE = dict(R=0.02, eps=0.001, f=0.3, spin=100.0, slip=0.3)


def step_study(steps: list[float]) -> list[dict]:
    ref = cm.package_solution(**SCENE)
    rows = []
    for h in steps:
        for friction, solver, sub in (("exact", "default", 1), ("exact", "tight", 1),
                                      ("native", "default", 1), ("native", "tight", 1)):
            kw = dict(friction=friction, solver=solver, timestep=h, substeps=sub)
            if friction == "native":
                kw.pop("substeps")
                kw["condim"] = 4
            if solver == "tight" and 2 * h > cm.TIGHT_SOLREF[0]:
                continue   # MuJoCo clamps timeconst to 2h: that is the default-like row again
            r = cm.ball_scene(**SCENE, **kw)
            rows.append(_row(r, ref, h, friction, solver, sub))
            print(f"  h = {h:g}: {friction} {solver}", file=sys.stderr, flush=True)
    r = cm.ball_scene(**SCENE, friction="exact", timestep=0.002, substeps=8)
    rows.append(_row(r, ref, 0.002, "exact", "default", 8))
    return rows


def _row(r, ref, h, friction, solver, sub) -> dict:
    def rel(a, b):
        return float("nan") if a is None else a / b - 1
    return dict(h=h, friction=friction, solver=solver, substeps=sub,
                spin=rel(r.spin_stop_time, ref.spin_stop_time),
                slip=rel(r.slip_stop_time, ref.slip_stop_time),
                vfin=rel(r.final_velocity, ref.final_velocity), steps=r.steps)


BASE_N = 8192


def cost_per_step(n: int, rounds: int) -> dict:
    """Seconds per step of each setup and ns per value of each baseline, fastest of the rounds
    (``bench_mujoco_scenes.step_costs`` on the one ball)."""
    from bench_mujoco_scenes import step_costs

    return step_costs([cm.Ball(**SCENE)], ("native", "exact", "pade"), n, rounds)


def _mujoco_version() -> str:
    return getattr(cm.require_mujoco(), "__version__", "?")


def chart(rows: list[dict], cost: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True,
                                 gridspec_kw={"width_ratios": [2.2, 1]})
    styles = {("exact", "default"): ("C0", "o", "MuJoCo + exact law, solref 0.02"),
              ("exact", "tight"): ("C0", "s", "MuJoCo + exact law, solref 0.004"),
              ("native", "default"): ("C1", "o", "native condim 4, solref 0.02"),
              ("native", "tight"): ("C1", "s", "native condim 4, solref 0.004")}
    for (fr, so), (c, mk, label) in styles.items():
        sel = [r for r in rows if r["friction"] == fr and r["solver"] == so and r["substeps"] == 1]
        if not sel:
            continue
        hs = [r["h"] * 1e3 for r in sel]
        ax.plot(hs, [abs(r["slip"]) for r in sel], color=c, marker=mk, ls="-", label=f"{label}: slip stop")
        ax.plot(hs, [max(abs(r["spin"]), 1e-7) for r in sel], color=c, marker=mk, ls=":",
                label=f"{label}: spin stop")
    sub = [r for r in rows if r["substeps"] > 1]
    for r in sub:
        ax.plot([r["h"] * 1e3], [abs(r["slip"])], "k*", ms=10, label=f"exact law, {r['substeps']} friction sub-steps: slip stop")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("MuJoCo time step h (ms)")
    ax.set_ylabel("|relative error| vs the package's exact solution")
    ax.legend(fontsize=6.5)
    ax.set_title("stop times, ball R = 20 mm, ε = 1 mm, f = 0.3, 100 rad/s, 0.3 m/s", fontsize=9)
    names = ["native", "exact", "pade"]
    bx.bar(["native\ncondim 4", "exact law\n(compiled)", "Padé law\n(compiled)"],
           [cost[n] / cost["native"] for n in names], color=["C1", "C0", "C2"])
    bx.set_ylabel("cost per step / native condim 4 (same run)")
    bx.set_yscale("log")
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="benchmarks/figures")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    steps = [0.004, 0.002, 0.001] if args.quick else [0.004, 0.002, 0.001, 0.0005, 0.00025]
    rows = step_study(steps)
    rounds = 3 if args.quick else 5
    cost = cost_per_step(300 if args.quick else 2000, rounds)
    lines = ["# The law inside MuJoCo: step study and cost", "",
             "`PYTHONPATH=src python benchmarks/bench_mujoco.py` (scene: R = 20 mm, ε = 1 mm, f = 0.3, "
             "spin 100 rad/s, slip 0.3 m/s; relative errors against `mujoco.package_solution`).", "",
             bb.machine_sentence() + f"  MuJoCo {_mujoco_version()}.", "",
             "| h (ms) | friction | solref | friction sub-steps | spin stop | slip stop | final speed | steps |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['h'] * 1e3:g} | {r['friction']} | {'0.02 1' if r['solver'] == 'default' else '0.004 1, impratio 10'} "
                     f"| {r['substeps']} | {r['spin']:+.2e} | {r['slip']:+.2e} | {r['vfin']:+.2e} | {r['steps']} |")
    base = {b: cost[b] for b in bb.BASELINES if np.isfinite(cost[b])}
    lines += ["", f"Cost per step (fastest of {rounds} interleaved rounds, same run, same scene state; h = 2 ms):", ""]
    lines += bb.speed_header(base, f"{BASE_N} values (np.arcsin on uniform x in [-1, 1])",
                             f"fastest of 20 calls in each of the same {rounds} rounds", per="step",
                             machine_line=False)
    lines += ["", "| step | µs | / native | × np.arcsin | × ref. loop |", "|---|---|---|---|---|"]
    for n in ("native", "exact", "pade"):
        lines.append(f"| {n} | {cost[n] * 1e6:.1f} | {cost[n] / cost['native']:.1f} | "
                     f"{bb.ratio_cells(cost[n] * 1e9, base)} |")
    (out / "mujoco.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    chart(rows, cost, out / "mujoco_step_study.png")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
