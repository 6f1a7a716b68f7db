"""``contensou-sym``: the command line.

Each subcommand is a thin shell around one function of the module that owns the work; the
modules are imported only when their subcommand runs, so ``contensou-sym --help`` is instant.

Bad arguments exit with status 2 and one ``error:`` line on stderr (after argparse's usage line):
argparse's own checks, the output paths below (checked before any work is done), and for
``simulate`` the numeric checks of μ, u0, v0 and --tol (``simulate --mu -1``, ``--mu nan``,
``--tol 0``); ``mujoco`` without MuJoCo installed, or with R, eps, f, spin, slip outside their
domain, also exits 2 with one line.  ``verify --only PATTERN`` that matches no check also exits 2.  ``verify --json PATH``
writes a list of records in the form of :data:`contensou_sym.verify.JSON_SCHEMA`; ``mujoco --json
PATH`` the table's rows (:class:`contensou_sym.mujoco.SceneResult` fields) with the machine and the
speed baselines, in the form of :data:`contensou_sym.mujoco_table.JSON_SCHEMA`.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys


def _new_file(path: str) -> str:
    """An output file: its folder must exist and it must not be a folder itself."""
    folder = os.path.dirname(path) or "."
    if os.path.isdir(path):
        raise argparse.ArgumentTypeError(f"{path!r} is a directory, not a file")
    if not os.path.isdir(folder):
        raise argparse.ArgumentTypeError(f"the folder {folder!r} does not exist")
    return path


def _out_dir(path: str) -> str:
    """An output folder (created if missing): it must not be an existing file."""
    if os.path.exists(path) and not os.path.isdir(path):
        raise argparse.ArgumentTypeError(f"{path!r} exists and is not a directory")
    return path


def _verify(args: argparse.Namespace) -> int:
    from .verification.verify import run

    return run(pattern=args.only, json_path=args.json, cache=True)


def _report(args: argparse.Namespace) -> int:
    from .teach.report import run

    return run(out_dir=args.out, only=args.only, pdf=args.pdf)


def _regenerate(args: argparse.Namespace) -> int:
    from .generate.codegen import regenerate

    return regenerate(check=args.check)


def _export(args: argparse.Namespace) -> int:
    from .generate.c_export import write

    for path in write(args.dir):
        print(f"wrote {path}")
    return 0


def _bench(args: argparse.Namespace) -> int:
    return importlib.import_module("contensou_sym.bench").main(args)


def _simulate(args: argparse.Namespace) -> int:
    return importlib.import_module("contensou_sym.simulate").main(args)


def _plot(args: argparse.Namespace) -> int:
    return importlib.import_module("contensou_sym.plots").main(args)


def _mujoco(args: argparse.Namespace) -> int:
    try:
        import mujoco  # noqa: F401  (only to fail early, with one line, when it is missing)
    except ImportError:
        print('contensou-sym mujoco: error: MuJoCo is not installed '
              '(pip install "contensou-sym[mujoco]")', file=sys.stderr)
        return 2
    return importlib.import_module("contensou_sym.mujoco_table").main(args)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="contensou-sym",
        description="Derive, verify and generate numeric code for the Contensou-Zhuravlev "
        "model of combined dry friction (Zhuravlev 1999).",
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    s = sub.add_parser("verify", help="run every check of the paper's formulas; exit 1 if any fails")
    s.add_argument("--only", metavar="PATTERN", help="run only checks whose name or equation matches")
    s.add_argument("--json", metavar="PATH", type=_new_file,
                   help="also write the records as JSON (a list of {name, equation, status, detail, seconds})")
    s.set_defaults(func=_verify)

    s = sub.add_parser("report", help="the worked solution of the paper as a static HTML site (index.html)",
                       description="Run the derivation scripts shipped with the package and write a static "
                       "HTML site: index.html, one page per step of the paper (formulas in MathML, the printed "
                       "formula beside the derived one, the verdicts and the checks of `contensou-sym verify`), "
                       "an errata page, the figures as SVG, and the same pages as Markdown. Nothing is fetched "
                       "at view time. The checks' records are reused from the last full `verify` run of this "
                       "source, else run first.")
    s.add_argument("--out", default="report", metavar="DIR", type=_out_dir, help="output folder (default: report)")
    s.add_argument("--only", metavar="PATTERN", help="build only the steps whose script name matches (glob)")
    s.add_argument("--pdf", action="store_true",
                   help="also print the whole reference as one PDF, DIR/contensou-sym.pdf (headless Chromium)")
    s.set_defaults(func=_report)

    s = sub.add_parser("regenerate", help="rewrite the generated numeric code from the derivation")
    s.add_argument("--check", action="store_true",
                   help="do not write; exit 1 with a diff if the committed code is stale")
    s.set_defaults(func=_regenerate)

    s = sub.add_parser("export", help="write the verified kernels as source code in another language",
                       description="Write the exact Hertz and uniform-pressure laws and the split ladder as C99 "
                       "(contensou.h, contensou.c; no dependency but libm), printed from the same programs as the "
                       "numba and NumPy kernels: compiled with -O2 -ffp-contract=off they give the same numbers "
                       "bit for bit.")
    s.add_argument("language", choices=("c",), help="the language (c: C99)")
    s.add_argument("dir", metavar="DIR", type=_out_dir, help="output folder (created if missing)")
    s.set_defaults(func=_export)

    # --- bench ---
    s = sub.add_parser("bench", help="speed and accuracy of every method, with charts")
    s.add_argument("--quick", action="store_true", help="fewer points and rounds")
    s.add_argument("--out", default="benchmarks/out", metavar="DIR", type=_out_dir,
                   help="where tables and charts go")
    s.set_defaults(func=_bench)

    # --- simulate ---
    s = sub.add_parser("simulate", help="the rolling sphere: slip time and plot of u, v against τ")
    s.add_argument("--mu", type=float, default=0.05, help="μ = ε/R")
    s.add_argument("--u0", type=float, default=1.0, help="initial R ω_z")
    s.add_argument("--v0", type=float, default=1.0, help="initial slip speed")
    s.add_argument("--law", choices=("exact", "pade"), default="exact",
                   help="friction law: exact (1.3)/(1.5) (default) or the Padé fits (1.4)/(1.6)")
    s.add_argument("--tol", type=float, default=None, metavar="TOL",
                   help="also print the cheapest slip model with τ* error ≤ TOL for μ ≤ --mu")
    s.add_argument("--out", default="simulate.png", metavar="PNG", type=_new_file, help="plot file")
    s.set_defaults(func=_simulate)

    # --- plot ---
    from .teach.plots import FIGURES

    s = sub.add_parser("plot", help="figures of the paper (Fig. 2, Fig. 4) and the package's charts")
    s.add_argument("--out", default="figures", metavar="DIR", type=_out_dir, help="output folder")
    s.add_argument("--only", choices=sorted(FIGURES), metavar="NAME",
                   help=f"draw only this figure: {', '.join(FIGURES)}")
    s.add_argument("--format", choices=("png", "svg"), default="png", help="file format (default png)")
    s.set_defaults(func=_plot)

    # --- mujoco ---
    s = sub.add_parser("mujoco", help="the ball scene in MuJoCo: the law against MuJoCo's own friction",
                       description="Without --scene: one ball sliding and spinning on a plane, every row of "
                       "MuJoCo's own friction beside the law and the package's exact solution. --scene billiard: "
                       "the break at pool shipped with the package (engines/data/billiard.xml), the law against "
                       "MuJoCo's condim-4 cones side by side (--out: each ball's path and spin). --scene balls: "
                       "16 balls, each ball's stop times against the exact solution.")
    s.add_argument("--R", type=float, default=0.02, help="ball radius (m)")
    s.add_argument("--eps", type=float, default=0.001, help="contact radius (m)")
    s.add_argument("--f", type=float, default=0.3, help="friction coefficient")
    s.add_argument("--spin", type=float, default=100.0, help="initial spin omega_z (rad/s)")
    s.add_argument("--slip", type=float, default=0.3, help="initial slip speed (m/s)")
    s.add_argument("--timestep", type=float, default=0.002, help="MuJoCo time step (s)")
    s.add_argument("--json", metavar="PATH", type=_new_file, help="also write the rows as JSON")
    s.add_argument("--out", default=None, metavar="PNG", type=_new_file, help="also chart the rows")
    s.add_argument("--scene", choices=("billiard", "balls"), default=None,
                   help="run a shipped scene instead of the one-ball table")
    s.add_argument("--t-end", type=float, default=4.0, help="duration of --scene billiard (s)")
    s.set_defaults(func=_mujoco)
    return p


def main(argv: list[str] | None = None) -> int:
    """Run the command line; a command-line run may write the derivation store (:mod:`.store`)."""
    args = build_parser().parse_args(argv)
    from .base.store import enable_writing

    enable_writing()
    return int(args.func(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
