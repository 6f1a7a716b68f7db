"""Choice of the compiled (numba) or pure-NumPy path for the generated kernels.

``jit`` is ``numba.njit(cache=True)`` when numba imports and the environment variable
``CONTENSOU_SYM_NO_NUMBA`` is not ``"1"``; otherwise it is the identity and the generated
``*_array`` functions (NumPy only, same expression trees) are used instead of the loops.
Compiled kernels are cached on disk by numba, so a fresh process loads them instead of
compiling them again.
"""

from __future__ import annotations

import os
from typing import Callable

__all__ = ["jit", "BACKEND"]


def _choose() -> tuple[Callable, str]:
    if os.environ.get("CONTENSOU_SYM_NO_NUMBA", "") == "1":
        return (lambda fn: fn), "numpy"
    try:
        import numba
    except ImportError:
        return (lambda fn: fn), "numpy"
    # error_model="numpy": 1/0 gives inf (as in NumPy) instead of raising ZeroDivisionError
    return numba.njit(cache=True, nogil=True, error_model="numpy"), "numba"


jit, BACKEND = _choose()
