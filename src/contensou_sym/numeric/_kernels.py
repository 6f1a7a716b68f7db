"""Choice of the compiled (numba) or pure-NumPy path for the generated kernels.

``BACKEND`` is ``"numba"`` when numba (and llvmlite) is installed and the environment variable
``CONTENSOU_SYM_NO_NUMBA`` is not ``"1"``; otherwise ``"numpy"``, ``jit`` is the identity and the
generated ``*_array`` functions (NumPy only, same expression trees) are used instead of the loops.

numba is found without being imported: ``jit`` wraps a function in a :class:`Kernel`, which imports
numba and hands the function to ``numba.njit(cache=True)`` on its first call, so
``import contensou_sym.numeric`` costs about an ``import numpy`` and a process pays for numba only
if it evaluates a kernel.  Compiled kernels are cached on disk by numba, so that first call loads
them instead of compiling them again.  A kernel called from another kernel is typed through
``Kernel._numba_type_`` (numba's hook for objects that stand for a jitted function), which compiles
the callee then.  Should numba be installed but fail to import, the kernels run as Python
functions (same arithmetic, slow) and a ``RuntimeWarning`` says so.

``product_error(a, b)`` is a·b − fl(a·b), exactly: one fused multiply-add in compiled code
(``llvm.fma``); the NumPy path computes the same exact value with Dekker's splitting, so the two
paths give the same numbers.
"""

from __future__ import annotations

import functools
import importlib.util
import os
import threading
import warnings
from typing import Any, Callable

__all__ = ["jit", "BACKEND", "Kernel", "product_error", "dekker_product_error", "evaluate"]


def dekker_product_error(a, b):
    """a·b − fl(a·b) by Dekker's splitting (exact barring overflow); a square (``b is a``)
    splits its factor once.

    fl(1/3)·3 = 1 − 2⁻⁵⁴ rounds to 1; the error is exact (rational arithmetic):

    >>> a, b = 1 / 3, 3.0
    >>> a * b, dekker_product_error(a, b) == -2.0**-54
    (1.0, True)
    >>> from fractions import Fraction
    >>> Fraction(a) * Fraction(b) - Fraction(a * b) == Fraction(dekker_product_error(a, b))
    True
    >>> dekker_product_error(0.1, 0.1) == product_error(0.1, 0.1)         # the fma of compiled code
    True
    """
    p = a * b
    c = 134217729.0 * a
    ah = c - (c - a)
    al = a - ah
    if b is a:
        bh, bl = ah, al
    else:
        c = 134217729.0 * b
        bh = c - (c - b)
        bl = b - bh
    return ((ah * bh - p) + ah * bl + al * bh) + al * bl


_fma: Any = None  # the llvm.fma intrinsic, defined when numba is imported (see _numba)


def _fma_product_error(a, b):
    """a·b − fl(a·b) = fma(a, b, −fl(a·b)), exact (compiled code only): the numba path's
    ``product_error``, the same numbers as :func:`dekker_product_error`.

    >>> from fractions import Fraction
    >>> a, b = 0.1, 0.3
    >>> Fraction(a) * Fraction(b) - Fraction(a * b) == Fraction(product_error(a, b))
    True
    >>> product_error(a, b) == dekker_product_error(a, b)
    True
    """
    return _fma(a, b, -(a * b))


_lock = threading.RLock()


@functools.lru_cache(maxsize=None)
def _numba() -> Callable | None:
    """Import numba once; return its ``njit`` decorator with the package's options (or ``None``,
    with a warning, if numba does not import)."""
    global _fma
    try:
        import numba
        from llvmlite import ir
        from numba.core import types
        from numba.extending import intrinsic
    except ImportError as exc:
        warnings.warn(f"numba is installed but does not import ({exc}); the kernels run as Python "
                      "functions (slow); set CONTENSOU_SYM_NO_NUMBA=1 for the NumPy path",
                      RuntimeWarning, stacklevel=3)
        return None

    @intrinsic
    def fma(typingctx, a, b, c):
        sig = types.float64(types.float64, types.float64, types.float64)

        def codegen(context, builder, signature, args):
            d = ir.DoubleType()
            fn = builder.module.declare_intrinsic("llvm.fma", [d], ir.FunctionType(d, [d, d, d]))
            return builder.call(fn, args)

        return sig, codegen

    _fma = fma
    # error_model="numpy": 1/0 gives inf (as in NumPy) instead of raising ZeroDivisionError
    return functools.partial(numba.njit, cache=True, nogil=True, error_model="numpy")


class Kernel:
    """A function that numba compiles (or loads from its cache) on the first call.

    ``py_func`` is the Python function; ``dispatcher`` the numba dispatcher (created on first
    access); calling the kernel calls the dispatcher.  ``fallback`` replaces ``py_func`` when numba
    does not import.  With numba installed (and ``CONTENSOU_SYM_NO_NUMBA`` unset) :func:`jit` is
    this class; otherwise it is the identity, so ``jit(f)(x)`` is ``f(x)`` either way:

    >>> kernel = Kernel(dekker_product_error)
    >>> kernel
    <Kernel dekker_product_error (not compiled)>
    >>> kernel(0.1, 0.3) == dekker_product_error(0.1, 0.3), kernel
    (True, <Kernel dekker_product_error (compiled)>)
    >>> kernel.py_func is dekker_product_error
    True
    >>> jit(dekker_product_error)(0.1, 0.3) == dekker_product_error(0.1, 0.3)
    True
    """

    def __init__(self, py_func: Callable, fallback: Callable | None = None, **options: Any) -> None:
        self.py_func = py_func
        self._fallback = fallback or py_func
        self._options = options
        self._dispatcher: Callable | None = None
        functools.update_wrapper(self, py_func)

    @property
    def dispatcher(self) -> Callable:
        d = self._dispatcher
        if d is None:
            with _lock:
                if self._dispatcher is None:
                    njit = _numba()
                    self._dispatcher = self._fallback if njit is None else njit(self.py_func, **self._options)
                d = self._dispatcher
        return d

    @property
    def _numba_type_(self) -> Any:
        """The numba type of the compiled function (how numba types a call from another kernel)."""
        return self.dispatcher._numba_type_

    def __call__(self, *args: Any) -> Any:
        d = self._dispatcher
        return (d if d is not None else self.dispatcher)(*args)

    def __repr__(self) -> str:
        state = "not compiled" if self._dispatcher is None else "compiled"
        return f"<Kernel {self.__qualname__} ({state})>"


def _identity(fn: Callable) -> Callable:
    """``jit`` without numba: the function itself, run by Python.

    >>> _identity(dekker_product_error) is dekker_product_error
    True
    """
    return fn


def _choose() -> tuple[Callable, str, Callable]:
    if os.environ.get("CONTENSOU_SYM_NO_NUMBA", "") == "1":
        return _identity, "numpy", dekker_product_error
    if importlib.util.find_spec("numba") is None or importlib.util.find_spec("llvmlite") is None:
        return _identity, "numpy", dekker_product_error
    return Kernel, "numba", Kernel(_fma_product_error, fallback=dekker_product_error)


jit, BACKEND, product_error = _choose()


def evaluate(k: Any, array: Callable, nout: int = 1, loop: Callable | None = None, out: Any = None) -> list:
    """``nout`` arrays of k's shape: the compiled ``loop(k, *outs)`` on the numba path (it returns
    how many k are not ≥ 0), else ``array(k)`` (NumPy), on k as a flat float64 array ≥ 0.

    Bad k (NaN, negative, wrong type) raise the ValueError of :func:`._validate.as_float_array`
    naming ``k``; scalars and 0-d input give NumPy scalars (:func:`._validate.restore`).  ``out``
    (an array, or a tuple of ``nout``, of k's shape and dtype float64,
    :func:`._validate.output_arrays`) receives the results, which are then those arrays (the
    compiled loop writes into them directly when they are contiguous: no new memory is touched).

    Any NumPy function of k ≥ 0 (``loop`` None), or a generated kernel and its loop:

    >>> import numpy as np
    >>> evaluate([1.0, 4.0], np.sqrt)
    [array([1., 2.])]
    >>> (x,) = evaluate(4.0, np.sqrt)
    >>> type(x).__name__, float(x)
    ('float64', 2.0)
    >>> out = np.empty(2)
    >>> evaluate([1.0, 4.0], np.sqrt, out=out)[0] is out
    True
    >>> from contensou_sym.numeric import _friction_generated as g
    >>> evaluate([0.0, 1.0], g.friction_array, 2, g.friction_loop)       # (F, M) at k = 0 and 1
    [array([0.        , 0.88357293]), array([0.58904862, 0.22089323])]
    >>> evaluate([1.0, -4.0], np.sqrt)
    Traceback (most recent call last):
        ...
    ValueError: k must be non-negative, got min -4.0
    """
    import numpy as np

    from ._validate import as_float_array, output_arrays, restore

    kk = as_float_array("k", k, check_values=False)
    targets = None if out is None else output_arrays(out, kk.shape, nout)
    flat = np.ascontiguousarray(kk).reshape(-1)
    if loop is not None and BACKEND == "numba":
        direct = targets is not None and all(t.flags.c_contiguous for t in targets)
        outs = [t.reshape(-1) for t in targets] if direct else [np.empty_like(flat) for _ in range(nout)]
        if loop(flat, *outs):
            as_float_array("k", kk, nonnegative=True)  # raises the ValueError that says why
        if direct:
            return list(targets)
    else:
        as_float_array("k", kk, nonnegative=True)
        res = array(flat)   # an array, or a tuple of nout arrays (a constant piece may give a scalar)
        outs = [np.broadcast_to(o, flat.shape).astype(np.float64) if np.shape(o) != flat.shape else o
                for o in (res if isinstance(res, (tuple, list)) else (res,))]
    if targets is not None:
        for t, o in zip(targets, outs):
            t[...] = o.reshape(kk.shape)
        return list(targets)
    return [restore(o.reshape(kk.shape), kk) for o in outs]
