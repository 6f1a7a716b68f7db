"""A deterministic cost model: weighted operation counts read off the code (no timing).

Used to choose between methods ("model no more than the problem needs") the same way on every
machine.  The unit is one floating-point addition or multiplication; the weights of the dearer
operations are the usual latency ratios of a current x86 core, rounded:

    + − × and comparisons 1,   ÷ and sqrt 4,   exp, log, log1p, expm1, atan, asin, … 20.

:func:`op_count` counts the operations in the source of a NumPy function by walking its syntax
tree, following calls to functions of the same module (the double-double helpers of the
generated kernels, say) and counting each call of a known NumPy function by its weight.  For a
branchy kernel the cost of its dearest piece is used (:func:`kernel_cost`).
"""

from __future__ import annotations

import ast
import inspect
import sys
import textwrap
from functools import lru_cache
from typing import Callable

__all__ = ["WEIGHTS", "op_count", "kernel_cost"]

WEIGHTS = {"flop": 1, "div": 4, "sqrt": 4, "transcendental": 20}

_CALLS = {
    **{name: WEIGHTS["sqrt"] for name in ("sqrt",)},
    **{name: WEIGHTS["transcendental"] for name in (
        "exp", "log", "log1p", "expm1", "arctan", "arcsin", "atan", "asin", "arctan2", "logaddexp",
        "cosh", "sinh", "tanh", "arccosh", "_libm_atan")},
    **{name: WEIGHTS["flop"] for name in ("minimum", "maximum", "where", "abs", "fabs", "min", "max", "fma")},
}


def _callee_name(node: ast.Call) -> str:
    f = node.func
    return f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else ""


@lru_cache(maxsize=None)
def op_count(fn: Callable, iterations: tuple[tuple[str, int], ...] = ()) -> int:
    """Weighted operation count of one call of ``fn`` (see the module docstring).

    Loops are not unrolled from the code: a function with a ``for`` or ``while`` loop raises
    ``ValueError`` (its cost depends on its data) unless ``iterations`` gives, for its name, the
    number of times its loop runs — ``(("_h_series", 46),)`` — and then the loop's body counts
    that many times (its header once); the same holds for the helpers it calls.

    >>> import numpy as np
    >>> def kernel(x):
    ...     return np.sqrt(x) / (1 + x * x)
    >>> op_count(kernel)                         # sqrt 4, ÷ 4, + 1, × 1
    10
    >>> def looping(x):
    ...     for _ in range(3):
    ...         x = x * x
    ...     return x
    >>> op_count(looping)
    Traceback (most recent call last):
        ...
    ValueError: looping has a loop: its operation count depends on the data
    >>> op_count(looping, (("looping", 3),))     # the loop's body (one ×) three times
    3
    """
    fn = getattr(fn, "py_func", fn)
    tree = ast.parse(textwrap.dedent(inspect.getsource(fn)))
    return _count(tree, fn, dict(iterations))


def _count(node: ast.AST, fn: Callable, iterations: dict[str, int]) -> int:
    """Weighted operations of the syntax tree ``node`` of ``fn``'s source."""
    if isinstance(node, (ast.For, ast.While)):
        if fn.__name__ not in iterations:
            raise ValueError(f"{fn.__name__} has a loop: its operation count depends on the data")
        head = _count(node.iter if isinstance(node, ast.For) else node.test, fn, iterations)
        body = sum(_count(b, fn, iterations) for b in node.body)
        return head + iterations[fn.__name__] * body
    total = 0
    if isinstance(node, ast.BinOp):
        if isinstance(node.op, ast.Div):
            total += WEIGHTS["div"]
        elif isinstance(node.op, ast.Pow):
            small = isinstance(node.right, ast.Constant) and node.right.value in (2, 2.0)
            total += WEIGHTS["flop"] if small else WEIGHTS["transcendental"]
        else:
            total += WEIGHTS["flop"]
    elif isinstance(node, (ast.Compare, ast.BoolOp)):
        total += WEIGHTS["flop"]
    elif isinstance(node, ast.Call):
        name = _callee_name(node)
        module = sys.modules[fn.__module__]
        helper = getattr(module, name, None)
        if name in _CALLS:
            total += _CALLS[name]
        elif callable(helper) and getattr(helper, "__module__", None) == fn.__module__:
            total += op_count(getattr(helper, "py_func", helper), tuple(sorted(iterations.items())))
    return total + sum(_count(child, fn, iterations) for child in ast.iter_child_nodes(node))


@lru_cache(maxsize=None)
def kernel_cost(name: str) -> int:
    """Cost per value of a generated friction kernel (``"force"``, ``"moment"``, ``"friction"``, …):
    the dearest of its pieces ``_piece_<name>_array_<i>`` in ``_generated``.

    >>> kernel_cost("friction") > kernel_cost("force") > 0
    True
    >>> kernel_cost("torque")
    Traceback (most recent call last):
        ...
    ValueError: no generated kernel named 'torque'
    """
    from . import _generated

    pieces = [getattr(_generated, a) for a in dir(_generated) if a.startswith(f"_piece_{name}_array_")]
    if not pieces:
        raise ValueError(f"no generated kernel named {name!r}")
    return max(op_count(p) for p in pieces)
