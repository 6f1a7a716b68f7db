"""``contensou-sym mujoco``: the ball scene's comparison table, printed, and optionally as JSON and
a chart (:func:`contensou_sym.mujoco.comparison`; MuJoCo is imported only when this runs)."""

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


def main(args: argparse.Namespace) -> int:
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
