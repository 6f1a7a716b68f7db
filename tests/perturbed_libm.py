"""Run every registered artifact's builder under a libm whose transcendental results are one ulp off.

Run as a script (``python tests/perturbed_libm.py``), it replaces NumPy's transcendental ufuncs,
``np.geomspace``/``np.logspace`` and, in every module of the package, the ``math`` module's
transcendental functions by versions whose results are moved by one ulp (up or down by the parity of the argument's last bit, as a
different libm or SIMD kernel would round them; exact zeros, infinities and NaN are kept), then
builds every artifact of ``codegen.ARTIFACTS`` with the NumPy twins of the kernels
(``CONTENSOU_SYM_NO_NUMBA=1``: numba would call the real libm) and no derivation store, and
prints one JSON object: for each artifact whether its text equals the committed file and the
problems of its property check, and how many perturbed calls were made.
"""

from __future__ import annotations

import json
import math
import os
import struct
import sys

os.environ["CONTENSOU_SYM_NO_NUMBA"] = "1"
os.environ["CONTENSOU_SYM_STORE"] = "off"

import numpy as np  # noqa: E402

UFUNCS = ("exp", "exp2", "expm1", "log", "log2", "log10", "log1p", "power", "sin", "cos", "tan",
          "arcsin", "arccos", "arctan", "arctan2", "sinh", "cosh", "tanh", "arcsinh", "arccosh", "arctanh")
MATH = ("exp", "expm1", "log", "log2", "log10", "log1p", "pow", "sin", "cos", "tan", "asin", "acos",
        "atan", "atan2", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh")
CALLS = {"count": 0}
#: the layers a builder can reach (the teaching site, the tools and the engines print nothing generated)
BUILDER_LAYERS = ("base", "numeric", "derive", "generate", "verification", "reference")


def _moved(result, argument):
    """``result`` one ulp up where the argument's last bit is 0, down where it is 1."""
    r = np.asarray(result)
    if r.dtype.kind != "f":
        return result
    CALLS["count"] += 1
    bits = np.asarray(argument, dtype=np.float64).view(np.uint64)
    towards = np.where((bits & np.uint64(1)) == 0, np.inf, -np.inf)
    out = np.where((r == 0) | ~np.isfinite(r), r, np.nextafter(r, towards))
    return out[()] if out.ndim == 0 else out


def _perturbed_ufunc(original):
    def ufunc(*args, **kwargs):
        out = kwargs.pop("out", None)
        moved = _moved(original(*args, **kwargs), args[0])
        if out is None:
            return moved
        target = out[0] if isinstance(out, tuple) else out
        target[...] = moved
        return target

    ufunc.__name__ = original.__name__
    return ufunc


def _perturbed_space(original):
    def space(*args, **kwargs):
        r = np.array(original(*args, **kwargs), dtype=np.float64)
        r[1:-1] = _moved(r[1:-1], r[1:-1])   # both ends are exact in every implementation
        return r

    return space


def _perturbed_math(original):
    def function(*args):
        r = original(*args)
        if r == 0 or not math.isfinite(r):
            return r
        CALLS["count"] += 1
        try:
            bits = struct.unpack("<Q", struct.pack("<d", float(args[0])))[0]
        except (OverflowError, TypeError):   # mpmath takes logarithms of huge integers
            bits = 0
        return math.nextafter(r, math.inf if bits % 2 == 0 else -math.inf)

    return function


def install() -> None:
    """Replace NumPy's functions for the rest of the process, and ``math`` in every module of the
    package (mpmath's own use of ``math``, for bit counts, is left alone: it does not round).
    The package's modules are imported first, so that each sees the replacement."""
    import importlib
    import pkgutil
    import types

    import contensou_sym

    for name in UFUNCS:
        setattr(np, name, _perturbed_ufunc(getattr(np, name)))
    np.geomspace, np.logspace = _perturbed_space(np.geomspace), _perturbed_space(np.logspace)
    perturbed_math = types.ModuleType("math")
    perturbed_math.__dict__.update(vars(math))
    for name in MATH:
        setattr(perturbed_math, name, _perturbed_math(getattr(math, name)))
    for info in pkgutil.walk_packages(contensou_sym.__path__, "contensou_sym."):
        if info.name.split(".")[1] not in BUILDER_LAYERS:
            continue
        module = importlib.import_module(info.name)
        if getattr(module, "math", None) is math:
            module.math = perturbed_math


def main() -> None:
    exp_half = float(np.exp(0.5))
    install()
    from contensou_sym.numeric import hypergeometric

    live = float(np.exp(0.5)) != exp_half and hypergeometric.math.log(3.0) != math.log(3.0)

    from contensou_sym import codegen

    report = {"perturbed": live, "artifacts": {}}
    for a in codegen.ARTIFACTS:
        before = CALLS["count"]
        text = a.text()
        problems = a.problems()
        report["artifacts"][a.path] = {"same": text == a.committed(), "problems": problems,
                                       "perturbed_calls": CALLS["count"] - before}
    report["perturbed_calls"] = CALLS["count"]
    json.dump(report, sys.stdout)


if __name__ == "__main__":
    main()
