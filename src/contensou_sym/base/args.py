"""Checks of scalar arguments shared by the symbolic, mpmath and numeric layers (pure Python).

The package's rule for bad input is a ``ValueError`` that names the argument, says the rule it
breaks and shows the value as a plain number (``-1.0``, never ``np.float64(-1.0)``).  Array
arguments of :mod:`contensou_sym.numeric` are checked by ``numeric/_validate.py``; this module
checks the scalar ones: integer counts and orders, real tolerances and parameters, names chosen
from a list, flags.  NumPy scalars and 0-d arrays are accepted like the Python numbers they hold;
``bool`` is never taken for a number.  mpmath is imported only by :func:`mp_real`, so the numeric
layer stays free of it.
"""

from __future__ import annotations

import math
import numbers
import operator
from typing import Any, Iterable

__all__ = ["show", "scalar", "integer", "real", "mp_real", "choice", "flag", "dps"]


def _unwrap(value: Any) -> Any:
    """The Python scalar held by a 0-d array (NumPy or anything with ``shape == ()`` and ``item``)."""
    if getattr(value, "shape", None) == () and callable(getattr(value, "item", None)):
        return value.item()
    return value


def scalar(value: Any) -> Any:
    """A 0-d array as the scalar it holds, and NumPy numbers as Python ``int``/``float`` (exactly);
    anything else unchanged (mpmath takes neither a float32 nor a 0-d array).

    >>> import numpy as np
    >>> scalar(np.float32(0.5)), scalar(np.array(3)), scalar("x")
    (0.5, 3, 'x')
    """
    value = _unwrap(value)
    if type(value).__module__ == "numpy" and not isinstance(value, bool) and type(value).__name__ != "bool_":
        if isinstance(value, numbers.Integral):
            return int(value)
        if isinstance(value, numbers.Real):
            return float(value)
    return value


def show(value: Any) -> str:
    """``value`` for a message: numbers plainly (``-1.0``, ``3``), strings quoted, others by repr.

    >>> import numpy as np
    >>> show(np.float64(-1.0)), show(3), show("hertz"), show(None)
    ('-1.0', '3', "'hertz'", 'None')
    """
    value = _unwrap(value)
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return repr(value)
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, float) or (isinstance(value, numbers.Real) and type(value).__module__ == "numpy"):
        return repr(float(value))
    if isinstance(value, numbers.Complex) and type(value).__module__ == "numpy":
        return repr(complex(value))
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _is_number(value: Any) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def _not_a_real(name: str, value: Any) -> str:
    kind = "a scalar" if getattr(value, "shape", ()) != () or isinstance(value, (list, tuple)) else "a real number"
    return f"{name} must be {kind}, got {show(value)}"


def _check_range(name: str, x, shown: str, isnan: bool, isinf: bool, *, positive: bool,
                 nonnegative: bool, finite: bool, maximum) -> None:
    """The domain rules shared by :func:`real` and :func:`mp_real` (``shown``: x for the message)."""
    if isnan:
        raise ValueError(f"{name} must not be NaN")
    if finite and isinf:
        raise ValueError(f"{name} must be finite, got {shown}")
    if positive and not x > 0:
        raise ValueError(f"{name} must be positive, got {shown}")
    if nonnegative and x < 0:
        raise ValueError(f"{name} must be >= 0, got {shown}")
    if maximum is not None and x > maximum:
        raise ValueError(f"{name} must be at most {show(maximum)}, got {shown}")


def integer(name: str, value: Any, *, minimum: int | None = None, allowed: Iterable[int] | None = None) -> int:
    """``value`` as an ``int`` (int, NumPy integer or 0-d integer array; not bool, not 2.0).

    >>> integer("order", 4, minimum=1)
    4
    >>> integer("order", 2.0)
    Traceback (most recent call last):
        ...
    ValueError: order must be an integer, got 2.0
    """
    v = _unwrap(value)
    if isinstance(v, bool) or not isinstance(v, numbers.Integral):
        raise ValueError(f"{name} must be an integer, got {show(value)}")
    v = operator.index(v)
    if allowed is not None:
        allowed = tuple(allowed)
        if v not in allowed:
            raise ValueError(f"{name} must be one of {', '.join(map(str, allowed))}, got {v}")
    if minimum is not None and v < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {v}")
    return v


def real(name: str, value: Any, *, positive: bool = False, nonnegative: bool = False,
         finite: bool = True, maximum: float | None = None) -> float:
    """``value`` as a ``float``: a real scalar (int, float, NumPy scalar, 0-d array), not NaN;
    finite unless ``finite=False`` (+inf then allowed, −inf only if nothing forbids negatives).

    >>> real("tol", 1e-6, positive=True)
    1e-06
    >>> real("tol", -1, positive=True)
    Traceback (most recent call last):
        ...
    ValueError: tol must be positive, got -1.0
    """
    v = _unwrap(value)
    if not _is_number(v):
        raise ValueError(_not_a_real(name, value))
    v = float(v)
    _check_range(name, v, show(v), math.isnan(v), math.isinf(v), positive=positive,
                 nonnegative=nonnegative, finite=finite, maximum=maximum)
    return v


def mp_real(name: str, value: Any, *, positive: bool = False, nonnegative: bool = False,
            finite: bool = True, maximum: Any = None):
    """``value`` as an ``mpmath.mpf`` at the current working precision.

    Accepted: Python and NumPy reals (taken exactly), 0-d arrays, mpf, and decimal strings
    (``"0.05"``, rounded once at the working precision); call inside ``mpmath.workdps``.

    >>> import mpmath
    >>> with mpmath.workdps(30):
    ...     print(mp_real("mu", "0.05", positive=True))
    0.05
    """
    import mpmath

    v = scalar(value)
    if isinstance(v, bool) or not isinstance(v, (numbers.Real, str, mpmath.mpf)):
        raise ValueError(_not_a_real(name, value))
    try:
        if isinstance(v, numbers.Rational) and not isinstance(v, int):
            x = mpmath.mpf(v.numerator) / v.denominator
        else:
            x = mpmath.mpf(v)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number, got {show(value)}") from None
    _check_range(name, x, show(value), mpmath.isnan(x), mpmath.isinf(x), positive=positive,
                 nonnegative=nonnegative, finite=finite, maximum=maximum)
    return x


def choice(name: str, value: Any, options: Iterable[str]) -> str:
    """``value`` if it is one of the strings ``options`` (any other type: ValueError, not TypeError).

    >>> choice("pressure", "hertz", ("hertz", "uniform"))
    'hertz'
    >>> choice("pressure", "flat", ("hertz", "uniform"))
    Traceback (most recent call last):
        ...
    ValueError: pressure must be one of 'hertz', 'uniform', got 'flat'
    """
    options = tuple(options)
    if not isinstance(value, str) or value not in options:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, options))}, got {show(value)}")
    return value


def flag(name: str, value: Any) -> bool:
    """``value`` as a ``bool``: True/False (or a NumPy bool), nothing else.

    >>> flag("at_rest", True)
    True
    >>> flag("at_rest", 1)
    Traceback (most recent call last):
        ...
    ValueError: at_rest must be True or False, got 1
    """
    v = _unwrap(value)
    if not isinstance(v, bool) and type(v).__name__ != "bool_":
        raise ValueError(f"{name} must be True or False, got {show(value)}")
    return bool(v)


def dps(value: Any, name: str = "dps") -> int:
    """Decimal digits of an mpmath computation: a positive integer.

    >>> dps(30)
    30
    """
    return integer(name, value, minimum=1)


#: the pressure laws of the contact: Hertz's, and the uniform pressure of a flat punch
PRESSURES = ("hertz", "uniform")


def pressure(value: Any) -> str:
    """``value`` if it names a pressure law of :data:`PRESSURES` (ValueError naming ``pressure``).

    >>> pressure("uniform")
    'uniform'
    """
    return choice("pressure", value, PRESSURES)
