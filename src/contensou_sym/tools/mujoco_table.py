"""``contensou-sym mujoco``: the ball scene's comparison table, printed, and optionally as JSON and
a chart (:func:`contensou_sym.mujoco.comparison`; MuJoCo is imported only when this runs); with
``--scene billiard`` the break at pool with the law and with MuJoCo's own cones side by side
(:func:`billiard_table`, :func:`billiard_chart`), with ``--scene balls`` a row of 16 balls, each
ball's stop times against the package's exact solution (:func:`balls_table`)."""

from __future__ import annotations

import argparse
import json
import math
import sys

from . import bench_baselines as bb
from ..engines import mujoco as cm

_TIME = {"type": ["number", "null"], "minimum": 0}
_RATIO = {"type": ["number", "null"], "minimum": 0}
#: What ``contensou-sym mujoco --json PATH`` writes: the machine and the two speed baselines of
#: :mod:`contensou_sym.bench_baselines` (measured after the rows, same process), and one record
#: per row of the table.
JSON_SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "type": "object",
    "additionalProperties": False,
    "required": ["machine", "baselines_ns_per_value", "baseline_values", "statistic", "reference_loop",
                 "command_line", "mujoco", "rows"],
    "properties": {
        "machine": {"type": "object"},                   # bench_baselines.machine()
        "baselines_ns_per_value": {"type": "object"},    # np.arcsin, reference loop (null: not timed)
        "baseline_values": {"type": "integer", "minimum": 1},
        "statistic": {"type": "string"},
        "reference_loop": {"type": "string"},
        "command_line": {"type": "string"},
        "mujoco": {"type": "string"},                    # MuJoCo's version
        "rows": {
            "type": "array",
            "minItems": 1,
            "items": {
                "type": "object",
                "additionalProperties": False,
                "required": ["row", "spin_stop_time", "slip_stop_time", "final_velocity", "steps",
                             "seconds_per_step", "step_over_np_arcsin", "step_over_reference_loop"],
                "properties": {
                    "row": {"type": "string"},
                    "spin_stop_time": _TIME,            # s; null: not stopped within the run
                    "slip_stop_time": _TIME,
                    "final_velocity": {"type": "number", "minimum": 0},   # m/s, rolling speed at the end
                    "steps": {"type": "integer", "minimum": 0},            # 0 for the package's solution
                    "seconds_per_step": {"type": "number", "minimum": 0},  # wall clock, this run
                    "step_over_np_arcsin": _RATIO,        # seconds_per_step / one np.arcsin value's time
                    "step_over_reference_loop": _RATIO,   # null for the package's solution (no steps)
                },
            },
        },
    },
}


def _fmt(t: float | None) -> str:
    return "not stopped" if t is None else f"{t:.4f}"


def table(rows: list[cm.SceneResult], ref: cm.SceneResult) -> str:
    """The rows as a Markdown table, times in s, ratios to the package's exact solution ``ref``."""
    lines = ["| row | spin stop (s) | / exact | slip stop (s) | / exact | final speed (m/s) | steps |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        rs = "" if r.spin_stop_time is None else f"{r.spin_stop_time / ref.spin_stop_time:.4f}"
        rv = "" if r.slip_stop_time is None else f"{r.slip_stop_time / ref.slip_stop_time:.4f}"
        lines.append(f"| {r.row} | {_fmt(r.spin_stop_time)} | {rs} | {_fmt(r.slip_stop_time)} | {rv} "
                     f"| {r.final_velocity:.5f} | {r.steps} |")
    return "\n".join(lines)


def chart(rows: list[cm.SceneResult], path: str) -> None:
    """Horizontal bars: spin-stop and slip-stop time of every row over the package's exact one."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ref = rows[0]
    names = [r.row for r in rows]
    spin = [float("nan") if r.spin_stop_time is None else r.spin_stop_time / ref.spin_stop_time for r in rows]
    slip = [float("nan") if r.slip_stop_time is None else r.slip_stop_time / ref.slip_stop_time for r in rows]
    fig, axes = plt.subplots(1, 2, figsize=(11, 0.32 * len(rows) + 1.5), sharey=True, constrained_layout=True)
    y = range(len(rows))
    for ax, vals, title in ((axes[0], spin, "spin-stop time / package exact"),
                            (axes[1], slip, "slip-stop time / package exact")):
        ax.barh(list(y), vals, color=["k"] + ["C0"] * 2 + ["C1"] * (len(rows) - 3))
        ax.axvline(1.0, color="0.4", ls=":")
        ax.set_title(title, fontsize=9)
        ax.set_xscale("log")
    axes[0].set_yticks(list(y))
    axes[0].set_yticklabels(names, fontsize=7)
    axes[0].invert_yaxis()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def json_record(rows: list[cm.SceneResult], baseline_values: int = 8192) -> dict:
    """The rows with the machine and both speed baselines (timed now, fastest of 5 rounds of 20
    calls on ``baseline_values`` values): each row's wall-clock time per step also as a ratio to
    one value of each baseline."""
    base = bb.time_baselines(baseline_values, rounds=5, calls=20)
    out = bb.metadata_record(base, baseline_values, "fastest of 5 rounds of 20 calls, after the rows")
    out["mujoco"] = getattr(cm.require_mujoco(), "__version__", "?")
    out["rows"] = []
    for r in rows:
        rec = {k: (None if v is None else (v if isinstance(v, str) else int(v) if k == "steps" else float(v)))
               for k, v in r.as_dict().items()}
        for key, ratio in zip(("step_over_np_arcsin", "step_over_reference_loop"),
                              bb.ratios(r.seconds_per_step * 1e9, base)):
            rec[key] = ratio if r.steps and math.isfinite(ratio) else None
        out["rows"].append(rec)
    return out


# ------------------------------------------------------------------ scenes ----------------------

#: the scenes of ``contensou-sym mujoco --scene NAME``
SCENES = ("billiard", "balls")


def billiard_table(runs: list[cm.BreakRun]) -> str:
    """Each ball's end position under the law (``runs[0]``) and under each other run, the
    distance between them, its path length and its largest |ω_z|, as Markdown."""
    law = runs[0]
    head = "| ball | law: end (x, y) m | path m | max \\|ω_z\\| rad/s |"
    rule = "|---|---|---|---|"
    for r in runs[1:]:
        head += f" {r.row}: end (x, y) | moved from law's end (m) | path m | max \\|ω_z\\| |"
        rule += "---|---|---|---|"
    lines = [head, rule]
    paths = [r.path_length() for r in runs]
    for i, name in enumerate(law.names):
        cells = [name]
        for j, r in enumerate(runs):
            x, y = r.xy[-1, i]
            cells.append(f"({x:+.3f}, {y:+.3f})")
            if j:
                cells.append(f"{float(((r.xy[-1, i] - law.xy[-1, i]) ** 2).sum() ** 0.5):.3f}")
            cells += [f"{paths[j][i]:.3f}", f"{float(abs(r.spin[:, i]).max()):.1f}"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def billiard_summary(runs: list[cm.BreakRun]) -> list[str]:
    """What the law changes, measured: at the cue ball's first impact (head-on, the same in every
    run up to rounding) its side spin before and after and the throw |Δp_y|/|Δp_x|
    (:meth:`~contensou_sym.mujoco.BreakRun.first_impact`); after it the break is chaotic, so the
    balls' end positions are compared with the law's and with those of the law's run whose cue
    ball started 1 µm aside (a run in ``runs`` whose row says "aside")."""
    law = runs[0]
    p = cm.billiard_parameters()
    out = []
    for r in runs:
        hit = r.first_impact()
        impact = "no impact within the run" if hit is None else (
            f"first impact at {hit['t']:.4f} s, side spin {abs(hit['spin_before']):.2f} -> "
            f"{abs(hit['spin_after']):.2f} rad/s, throw |dp_y|/|dp_x| = {hit['throw']:.4f} "
            f"(ball on ball f = {p['f_ball']:g})")
        out.append(f"{r.row}: {impact}; {r.steps} steps, {r.seconds_per_step * 1e6:.0f} us/step "
                   "(this run, recording included)")
    for r in runs[1:]:
        moved = ((r.xy[-1] - law.xy[-1]) ** 2).sum(axis=1) ** 0.5
        out.append(f"end positions, {r.row} against the law: {moved.mean():.3f} m apart on average "
                   f"(largest {moved.max():.3f} m, {law.names[int(moved.argmax())]})")
    return out


def billiard_chart(runs: list[cm.BreakRun], path: str) -> None:
    """Each ball's path on the table, one panel per run, and |ω_z| against t (law solid, the
    other runs dashed and dotted)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(runs) + 1, figsize=(5.2 * (len(runs) + 1), 3.6), constrained_layout=True)
    colours = plt.cm.tab20(range(len(runs[0].names)))
    for ax, r in zip(axes, runs):
        ax.add_patch(plt.Rectangle((-1.27, -0.635), 2.54, 1.27, fill=False, color="0.3"))
        for i, name in enumerate(r.names):
            ax.plot(r.xy[:, i, 0], r.xy[:, i, 1], color="k" if i == 0 else colours[i], lw=1.4 if i == 0 else 0.8)
            ax.plot(*r.xy[-1, i], "o", ms=3, color="k" if i == 0 else colours[i])
        ax.set_aspect("equal")
        ax.set_xlim(-1.35, 1.35)
        ax.set_ylim(-0.72, 0.72)
        ax.set_title(f"{r.row}: paths, {r.times[-1]:.1f} s", fontsize=9)
    ax = axes[-1]
    for r, ls in zip(runs, ("-", "--", ":")):
        for i in range(len(r.names)):
            w = abs(r.spin[:, i])
            ax.plot(r.times, w, ls, color="k" if i == 0 else colours[i], lw=1.2 if i == 0 else 0.6,
                    label=r.row if i == 0 else None)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("|ω_z| (rad/s)")
    ax.set_title("spin about the vertical (cue ball black)", fontsize=9)
    ax.legend(fontsize=7)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def balls_rows(balls: list[cm.Ball], timestep: float = 0.002) -> tuple[list, list, list]:
    """(the package's exact solutions, MuJoCo + exact law, MuJoCo's condim-4 elliptic cone with
    the derived torsional coefficient and the tightened solver), one row per ball each."""
    exact = [cm.package_solution(b.R, b.eps, b.f, b.spin, b.slip) for b in balls]
    law = cm.balls_scene(balls, "exact", timestep=timestep)
    native = cm.balls_scene(balls, "native", condim=4, solver="tight", timestep=timestep)
    return exact, law, native


def _rel(a: float | None, b: float) -> str:
    return "not stopped" if a is None else f"{a / b - 1:+.2e}"


def balls_table(balls: list[cm.Ball], exact: list, law: list, native: list, timestep: float = 0.002) -> str:
    """Each ball's stop times: the package's exact solution, and the relative error of MuJoCo +
    exact law and of the native cone; λh/2 is backward Euler's first-order error on the slip's
    exponential decay at rate λ = (7/2) g f F'(0)/(ε ω_0) (:mod:`contensou_sym.mujoco.implicit`)."""
    from contensou_sym.numeric._sphere_generated import F_SLOPE_AT_ZERO

    lines = ["| ball | R mm | ε mm | f | spin rad/s | slip m/s | spin stop s (exact) | law | native c4 "
             "| slip stop s (exact) | law | native c4 | λh/2 |", "|---" * 13 + "|"]
    for i, (b, e, lw, nt) in enumerate(zip(balls, exact, law, native)):
        lam = 3.5 * cm.G * b.f * F_SLOPE_AT_ZERO / (b.eps * b.spin)
        lines.append(f"| {i} | {b.R * 1e3:g} | {b.eps * 1e3:.3g} | {b.f:g} | {b.spin:g} | {b.slip:g} "
                     f"| {e.spin_stop_time:.4f} | {_rel(lw.spin_stop_time, e.spin_stop_time)} "
                     f"| {_rel(nt.spin_stop_time, e.spin_stop_time)} | {e.slip_stop_time:.4f} "
                     f"| {_rel(lw.slip_stop_time, e.slip_stop_time)} | {_rel(nt.slip_stop_time, e.slip_stop_time)} "
                     f"| {lam * timestep / 2:.3f} |")
    return "\n".join(lines)


def scene_main(args: argparse.Namespace) -> int:
    """``contensou-sym mujoco --scene NAME`` (:data:`SCENES`)."""
    if args.scene == "billiard":
        if args.json:
            print("contensou-sym mujoco: error: --json is for the ball table and --scene balls", file=sys.stderr)
            return 2
        try:
            runs = [cm.billiard_break("exact", t_end=args.t_end),
                    *(cm.billiard_break("native", cone=cone, t_end=args.t_end) for cone in ("elliptic", "pyramidal")),
                    cm.billiard_break("exact", t_end=args.t_end, offset=1e-6)]
        except ValueError as exc:
            print(f"contensou-sym mujoco: error: {exc}", file=sys.stderr)
            return 2
        p = cm.billiard_parameters()
        print(f"break at pool (engines/data/billiard.xml): ball on cloth eps = {p['eps_cloth']:g} m, "
              f"f = {p['f_cloth']:g}; ball on ball eps = {p['eps_ball']:g} m, f = {p['f_ball']:g}; "
              f"{runs[0].times[-1]:g} s")
        print(billiard_table(runs[:3]))
        for line in billiard_summary(runs):
            print(line)
        if args.out:
            billiard_chart(runs[:3], args.out)
            print(f"chart written to {args.out}")
        return 0
    balls = cm.row_of_balls(16)
    exact, law, native = balls_rows(balls, args.timestep)
    print(f"16 balls on a plane (contensou_sym.mujoco.row_of_balls), MuJoCo step {args.timestep:g} s; "
          f"relative errors against the package's exact solution; stopped = below {cm.STOP_FRACTION:g} of the start")
    print(balls_table(balls, exact, law, native, args.timestep))
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(json_record([*exact, *law, *native]), fh, indent=1)
        print(f"rows written to {args.json}")
    return 0


def main(args: argparse.Namespace) -> int:
    if getattr(args, "scene", None):
        return scene_main(args)
    try:
        rows = cm.comparison(args.R, args.eps, args.f, args.spin, args.slip, timestep=args.timestep)
    except ValueError as exc:
        print(f"contensou-sym mujoco: error: {exc}", file=sys.stderr)
        return 2
    ref = rows[0]
    print(f"ball R = {args.R:g} m, eps = {args.eps:g} m, f = {args.f:g}, spin {args.spin:g} rad/s, "
          f"slip {args.slip:g} m/s, MuJoCo step {args.timestep:g} s; stopped = below "
          f"{cm.STOP_FRACTION:g} of the start")
    print(f"torsional coefficient: law {cm.torsional_coefficient(args.eps, args.f):.6g} m, "
          f"patch diameter {cm.torsional_coefficient(args.eps, args.f, reading='diameter'):.6g} m "
          f"({cm.pivot_moment_ratio(args.f):.3f}x the law's pivoting moment)")
    print(table(rows, ref))
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(json_record(rows), fh, indent=1)
        print(f"rows written to {args.json}")
    if args.out:
        chart(rows, args.out)
        print(f"chart written to {args.out}")
    return 0
