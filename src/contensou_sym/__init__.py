"""contensou-sym: the Contensou–Zhuravlev model of combined dry friction, derived and verified.

The package is in layers (``DESIGN.md``), one folder each, imports pointing down:

    base/          argument checks, the derivation store (imports nothing of the package)
    numeric/       run: float64 kernels (NumPy, numba), no SymPy, no mpmath
    derive/        the mathematics in SymPy: contact, analysis, pade, rational, sphere, ...
    generate/      the code generator, its registry and the committed fitted data
    verification/  the paper's printed formulas, the verdicts, ``verify`` and its checks
    engines/       bridges to physics engines (MuJoCo)
    teach/         the teaching site (``contensou-sym report``)
    tools/         benchmarks and their baselines, the simulation and MuJoCo-table commands
    reference.py   apart: the model from first principles in mpmath, importing nothing of the package

The public names of the modules are kept: ``contensou_sym.contact`` is
``contensou_sym.derive.contact``, ``contensou_sym.paper`` is ``contensou_sym.verification.paper``
and so on (:data:`PUBLIC`); ``import contensou_sym.contact`` imports that module, under both names.
Nothing is imported here, so ``import contensou_sym.numeric`` stays free of SymPy.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys

__version__ = "0.1.0"

#: public module name → the module of its layer
PUBLIC = {
    **{name: f"derive.{name}" for name in ("symbols", "calculus", "contact", "analysis", "closed_forms", "pade",
                                           "rational", "split_ladder", "sphere", "similarity", "asymptotics",
                                           "uniform")},
    **{name: f"generate.{name}" for name in ("stable_forms", "codegen", "model_choice")},
    **{name: f"verification.{name}" for name in ("paper", "verdicts", "verify")},
    **{name: f"teach.{name}" for name in ("report", "display", "mathml", "plots")},
    "mujoco": "engines.mujoco",
    **{name: f"tools.{name}" for name in ("bench", "bench_baselines", "simulate", "mujoco_table")},
    "store": "base.store",
}


class _PublicNames(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Finds ``contensou_sym.<public name>`` and loads it as the module of its layer (one object)."""

    def find_spec(self, fullname, path=None, target=None):
        package, _, name = fullname.rpartition(".")
        if package == __name__ and name in PUBLIC:
            return importlib.util.spec_from_loader(fullname, self)
        return None

    def create_module(self, spec):
        module = importlib.import_module(f"{__name__}.{PUBLIC[spec.name.rpartition('.')[2]]}")
        spec.loader_state = module.__spec__   # the import system gives the module this spec ...
        return module

    def exec_module(self, module):
        module.__spec__ = module.__spec__.loader_state   # ... and here it gets its own back


if not any(isinstance(f, _PublicNames) for f in sys.meta_path):
    sys.meta_path.append(_PublicNames())


def __getattr__(name: str):
    if name in PUBLIC:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
