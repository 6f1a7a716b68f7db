"""Choice of the compiled (numba) or pure-NumPy path for the generated kernels.

``jit`` is ``numba.njit(cache=True)`` when numba imports and the environment variable
``CONTENSOU_SYM_NO_NUMBA`` is not ``"1"``; otherwise it is the identity and the generated
``*_array`` functions (NumPy only, same expression trees) are used instead of the loops.
Compiled kernels are cached on disk by numba, so a fresh process loads them instead of
compiling them again.

``product_error(a, b)`` is a·b − fl(a·b), exactly: one fused multiply-add in compiled code
(``llvm.fma``); the NumPy path computes the same exact value with Dekker's splitting, so the two
paths give the same numbers.
"""

from __future__ import annotations

import os
from typing import Callable

__all__ = ["jit", "BACKEND", "product_error", "dekker_product_error"]


def dekker_product_error(a, b):
    """a·b − fl(a·b) by Dekker's splitting (exact barring overflow)."""
    p = a * b
    c = 134217729.0 * a
    ah = c - (c - a)
    al = a - ah
    c = 134217729.0 * b
    bh = c - (c - b)
    bl = b - bh
    return ((ah * bh - p) + ah * bl + al * bh) + al * bl


def _choose() -> tuple[Callable, str, Callable]:
    if os.environ.get("CONTENSOU_SYM_NO_NUMBA", "") == "1":
        return (lambda fn: fn), "numpy", dekker_product_error
    try:
        import numba
        from llvmlite import ir
        from numba.core import types
        from numba.extending import intrinsic
    except ImportError:
        return (lambda fn: fn), "numpy", dekker_product_error

    @intrinsic
    def _fma(typingctx, a, b, c):
        sig = types.float64(types.float64, types.float64, types.float64)

        def codegen(context, builder, signature, args):
            d = ir.DoubleType()
            fn = builder.module.declare_intrinsic("llvm.fma", [d], ir.FunctionType(d, [d, d, d]))
            return builder.call(fn, args)

        return sig, codegen

    # error_model="numpy": 1/0 gives inf (as in NumPy) instead of raising ZeroDivisionError
    jit = numba.njit(cache=True, nogil=True, error_model="numpy")

    @jit
    def product_error(a, b):
        return _fma(a, b, -(a * b))

    return jit, "numba", product_error


jit, BACKEND, product_error = _choose()
