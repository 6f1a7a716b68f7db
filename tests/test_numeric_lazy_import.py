"""``import contensou_sym.numeric`` imports neither numba nor SymPy nor mpmath (numba is imported
by the first kernel call: numeric._kernels.Kernel), and the compiled path still works after it."""

import os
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
    code = ("import sys, contensou_sym.numeric as cn; from contensou_sym.numeric import _friction_generated as g; "
            "before = 'numba' in sys.modules; f, m = cn.friction(2.0); "
            "print(before, 'numba' in sys.modules, cn.backend(), type(g.friction_loop.dispatcher).__name__, "
            "float(f) == float(cn.force(2.0)))")
    assert _fresh(code) == "False True numba CPUDispatcher True"


def test_kernel_wraps_its_function():
    if _kernels.BACKEND != "numba":
        pytest.skip("numba not installed")
    from contensou_sym.numeric import _friction_generated as _generated

    k = _generated.friction_loop
    assert isinstance(k, _kernels.Kernel)
    assert k.__name__ == "friction_loop" and k.__module__ == _generated.__name__
    assert callable(k.py_func) and k.py_func.__name__ == "friction_loop"


def test_numba_that_does_not_import_falls_back_to_python(tmp_path):
    """A numba that is found but fails to import: the kernels run as Python functions (same
    values as the NumPy path, ≤ 1 ulp from libm's atan) with a RuntimeWarning."""
    (tmp_path / "numba").mkdir()
    (tmp_path / "numba" / "__init__.py").write_text("raise ImportError('broken numba for the test')\n")
    code = ("import sys, warnings; sys.path.insert(0, sys.argv[1]); import numpy as np; "
            "import contensou_sym.numeric as cn; assert cn.backend() == 'numba'; "
            "k = np.array([0.0, 0.5, 1.0, 1.2, 1.7, 3.0, 1e10, np.inf]); "
            "with_w = warnings.catch_warnings(record=True); w = with_w.__enter__(); "
            "warnings.simplefilter('always'); f, m = cn.friction(k); with_w.__exit__(None, None, None); "
            "from contensou_sym.numeric import _friction_generated as g; f2, m2 = g.friction_array(k); "
            "print(any(issubclass(x.category, RuntimeWarning) and 'does not import' in str(x.message) for x in w), "
            "bool(np.all(np.abs(f - f2) <= 2e-16 * np.abs(f2)) and np.all(np.abs(m - m2) <= 2e-16 * np.abs(m2))))")
    env = {key: v for key, v in os.environ.items() if key != "CONTENSOU_SYM_NO_NUMBA"}   # numba found, broken
    out = subprocess.run([sys.executable, "-c", code, str(tmp_path)], capture_output=True, text=True, env=env)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "True True"
