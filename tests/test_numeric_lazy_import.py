"""``import contensou_sym.numeric`` imports neither numba nor SymPy nor mpmath (numba is imported
by the first kernel call: numeric._kernels.Kernel), and the compiled path still works after it."""

import subprocess
import sys

import pytest

from contensou_sym.numeric import _kernels


def _fresh(code: str) -> str:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True).stdout.strip()


def test_import_puts_no_numba_sympy_mpmath_in_sys_modules():
    code = ("import sys, contensou_sym.numeric; "
            "print(sorted(m for m in ('numba', 'llvmlite', 'sympy', 'mpmath') if m in sys.modules))")
    assert _fresh(code) == "[]"


@pytest.mark.skipif(_kernels.BACKEND != "numba", reason="numba not installed")
def test_first_call_compiles_and_keeps_the_backend():
    code = ("import sys, contensou_sym.numeric as cn; from contensou_sym.numeric import _generated as g; "
            "before = 'numba' in sys.modules; f, m = cn.friction(2.0); "
            "print(before, 'numba' in sys.modules, cn.backend(), type(g.friction_loop.dispatcher).__name__, "
            "float(f) == float(cn.force(2.0)))")
    assert _fresh(code) == "False True numba CPUDispatcher True"


def test_kernel_wraps_its_function():
    if _kernels.BACKEND != "numba":
        pytest.skip("numba not installed")
    from contensou_sym.numeric import _generated

    k = _generated.friction_loop
    assert isinstance(k, _kernels.Kernel)
    assert k.__name__ == "friction_loop" and k.__module__ == _generated.__name__
    assert callable(k.py_func) and k.py_func.__name__ == "friction_loop"
