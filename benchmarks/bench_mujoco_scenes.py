"""Scenes of many contacts driven by the law: cost per step against MuJoCo's native condim-4 step of
the same scene, each ball's stop times against the package's exact solution, and the break at pool.

    PYTHONPATH=src .venv/bin/python benchmarks/bench_mujoco_scenes.py [--quick] [--out benchmarks/figures]

a. Cost per step, 16 and 256 balls (``mujoco.row_of_balls``: each ball its own R, ε, f, spin and
   slip, every one sliding and spinning, one lane each): MuJoCo at condim 1 with
   ``LawContacts.step()`` (exact and Padé law, compiled) against MuJoCo's own condim-4 elliptic
   step (``mj_step``, torsional coefficient ``torsional_coefficient``) of the same balls from the
   same state; fastest of interleaved rounds, with the two baselines of
   ``contensou_sym.bench_baselines`` timed in the same rounds.  A law object (``numeric.law``)
   runs the same kernel as Python: timed on 16 balls only.
b. Accuracy, 16 balls at h = 2 ms: each ball's spin-stop and slip-stop time against
   ``mujoco.package_solution`` for its own parameters (exact law; MuJoCo's condim-4 elliptic cone,
   tightened solver, for contrast; the exact law with 8 friction sub-steps).
c. The break at pool (``engines/data/billiard.xml``): ``contensou-sym mujoco --scene billiard``'s
   table, summary and chart.

Writes ``mujoco_scenes.md`` and ``mujoco_billiard.png``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from contensou_sym import bench_baselines as bb
from contensou_sym import mujoco as cm
from contensou_sym import mujoco_table as mt
from contensou_sym import numeric as cn

BASE_N = 8192
SETUPS = ("native", "exact", "pade")


def _launched(balls, condim: int, frictions=None):
    """Model and data of the balls settled on the plane and launched (each its spin and slip)."""
    mj = cm.require_mujoco()
    xml = cm.balls_xml([b.R for b in balls], condim=condim, frictions=frictions)
    m = mj.MjModel.from_xml_string(xml)
    d = mj.MjData(m)
    for _ in range(150):
        mj.mj_step(m, d)
    d.qvel[:] = 0.0
    adr = m.body_dofadr[m.geom_bodyid[[m.geom(f"ball{i}").id for i in range(len(balls))]]]
    d.qvel[adr] = [b.slip for b in balls]
    d.qvel[adr + 5] = [b.spin for b in balls]
    return m, d


def step_costs(balls, setups=SETUPS, n: int = 500, rounds: int = 5) -> dict[str, float]:
    """Seconds per step of each setup ("native": condim-4 ``mj_step``; a law: ``LawContacts.step``)
    and ns per value of each baseline: fastest of ``rounds`` interleaved rounds of ``n`` steps from
    the same state."""
    mj = cm.require_mujoco()
    names = [f"ball{i}" for i in range(len(balls))]
    made = {}
    for s in setups:
        if s == "native":
            m, d = _launched(balls, 4, [(b.f, cm.torsional_coefficient(b.eps, b.f), 1e-4) for b in balls])
            lc = None
        else:
            m, d = _launched(balls, 1)
            law = cn.law(1e-3) if s == "law(1e-3)" else s
            lc = cm.LawContacts(m, d, names, eps=[b.eps for b in balls], f=[b.f for b in balls], law=law)
        made[s] = (m, d, lc, d.qpos.copy(), d.qvel.copy())
    best = {name: np.inf for name in (*setups, *bb.BASELINES)}
    for _ in range(rounds):
        for name, ns in bb.time_baselines(BASE_N, rounds=1, calls=20).items():
            best[name] = min(best[name], ns)
        for s, (m, d, lc, q0, v0) in made.items():
            d.qpos[:], d.qvel[:] = q0, v0
            mj.mj_forward(m, d)
            if lc is not None:
                lc.after_step()          # N of this state
            t0 = time.perf_counter()
            if lc is None:
                for _ in range(n):
                    mj.mj_step(m, d)
            else:
                for _ in range(n):
                    lc.step()
            best[s] = min(best[s], (time.perf_counter() - t0) / n)
    return best


def cost_table(costs: dict[int, dict[str, float]], rounds: int, steps: dict[int, int]) -> list[str]:
    base = {}
    for c in costs.values():
        for b in bb.BASELINES:
            if np.isfinite(c.get(b, np.nan)):
                base[b] = min(base.get(b, np.inf), c[b])
    lines = bb.speed_header(base, f"{BASE_N} values (np.arcsin on uniform x in [-1, 1])",
                            f"fastest of 20 calls in each of the same {rounds} rounds (fastest over both scenes)",
                            per="step", machine_line=False)
    lines += ["", "| balls | step | µs | / native condim 4 | × np.arcsin | × ref. loop |", "|---|---|---|---|---|---|"]
    for nb, c in costs.items():
        for s in c:
            if s in bb.BASELINES:
                continue
            lines.append(f"| {nb} | {s if s == 'native' else 'MuJoCo condim 1 + ' + s + ' law'} "
                         f"| {c[s] * 1e6:.1f} | {c[s] / c['native']:.2f} | {bb.ratio_cells(c[s] * 1e9, base)} |")
    lines += ["", "(" + ", ".join(f"{nb} balls: fastest of {rounds} rounds of {steps[nb]} steps" for nb in costs) + ")"]
    return lines


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="benchmarks/figures")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rounds = 3 if args.quick else 5
    steps = {16: 300 if args.quick else 2000, 256: 50 if args.quick else 300}
    costs = {}
    for nb in (16, 256):
        setups = (*SETUPS, "law(1e-3)") if nb == 16 else SETUPS
        costs[nb] = step_costs(cm.row_of_balls(nb), setups, steps[nb], rounds)
        print(f"  cost: {nb} balls", file=sys.stderr, flush=True)
    lines = ["# Scenes of many contacts driven by the law", "",
             "`PYTHONPATH=src .venv/bin/python benchmarks/bench_mujoco_scenes.py` "
             "(`contensou_sym.mujoco.row_of_balls`: ball i has R = 15, 20, 25, 30 mm, f = 0.2 ... 0.5, "
             "ε = 3–7 % of R, spin 60 + 6 i rad/s, slip 0.1 + 0.02 i m/s; 256 balls repeat the 16; "
             "h = 2 ms, MuJoCo's default solref).", "",
             bb.machine_sentence() + f"  MuJoCo {getattr(cm.require_mujoco(), '__version__', '?')}.", "",
             "## Cost per step", "",
             "Each ball sliding and spinning on the plane; the same balls from the same state in each setup; "
             "\"native condim 4\" is MuJoCo's own elliptic cone (`mj_step`), the law rows MuJoCo at condim 1 "
             "with `LawContacts.step()` (`mj_step1`, the compiled law at every contact, `mj_step2`); "
             "\"law(1e-3)\" is a `numeric.law` object, run as Python.", ""]
    lines += cost_table(costs, rounds, steps)
    balls = cm.row_of_balls(16)
    exact, law, native = mt.balls_rows(balls)
    sub8 = cm.balls_scene(balls, "exact", substeps=8)
    print("  accuracy", file=sys.stderr, flush=True)
    lines += ["", "## Accuracy: each ball against the package's exact solution", "",
              "Relative error of each ball's spin-stop and slip-stop time (below 1e-3 of the start) against "
              "`package_solution` for its own (R, ε, f, spin, slip); native = condim-4 elliptic, derived "
              "torsional coefficient, tightened solver (solref 0.004 1, impratio 10).", ""]
    table = mt.balls_table(balls, exact, law, native).splitlines()
    lines += [table[0] + " slip, law, 8 sub-steps |", table[1] + "---|"]
    for row, e, s8 in zip(table[2:], exact, sub8):
        lines.append(row + f" {s8.slip_stop_time / e.slip_stop_time - 1:+.2e} |")
    spin_err = max(abs(lw.spin_stop_time / e.spin_stop_time - 1) for lw, e in zip(law, exact))
    slip_err = [lw.slip_stop_time / e.slip_stop_time - 1 for lw, e in zip(law, exact)]
    slip8 = [s.slip_stop_time / e.slip_stop_time - 1 for s, e in zip(sub8, exact)]
    lines += ["", f"Largest spin-stop error of the law: {spin_err:.2e}.  Slip-stop error of the law: "
              f"{min(slip_err):+.3f} to {max(slip_err):+.3f} (8 friction sub-steps: {min(slip8):+.3f} to "
              f"{max(slip8):+.3f})."]
    runs = [cm.billiard_break("exact"),
            *(cm.billiard_break("native", cone=cone) for cone in ("elliptic", "pyramidal")),
            cm.billiard_break("exact", offset=1e-6)]
    print("  billiard", file=sys.stderr, flush=True)
    mt.billiard_chart(runs[:3], str(out / "mujoco_billiard.png"))
    p = cm.billiard_parameters()
    lines += ["", "## The break at pool", "",
              f"`contensou-sym mujoco --scene billiard --out benchmarks/figures/mujoco_billiard.png` "
              f"(ball on cloth ε = {p['eps_cloth']:g} m, f = {p['f_cloth']:g}; ball on ball ε = {p['eps_ball']:g} m, "
              f"f = {p['f_ball']:g}; 4 s at h = 0.5 ms):", "", mt.billiard_table(runs[:3]), ""]
    lines += [f"* {line}" for line in mt.billiard_summary(runs)]
    lines += ["", "![break](mujoco_billiard.png)"]
    (out / "mujoco_scenes.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
