"""The arguments of the reference, checked: ValueError naming the argument and the rule."""

from __future__ import annotations

import numbers

from mpmath import mp, mpf

__all__ = ["PRESSURES", "scalar", "show", "check_pressure", "check_dps", "parse_k", "parse_nonneg", "check_law"]

PRESSURES = ("hertz", "uniform")


def scalar(value: object) -> object:
    """A 0-d array as the Python scalar it holds, NumPy scalars as Python int/float (exactly).

    mpmath takes neither a NumPy float32 nor a 0-d array; ``bool`` (and NumPy bools) stay as they
    are, to be refused by the callers.
    """
    if getattr(value, "shape", None) == () and callable(getattr(value, "item", None)):
        value = value.item()
    if type(value).__module__ == "numpy" and not isinstance(value, (bool, mpf)):
        if isinstance(value, numbers.Integral):
            return int(value)
        if isinstance(value, numbers.Real):
            return float(value)
    return value


def show(value: object) -> str:
    """``value`` for a message: plain numbers (``-1.0``, not ``np.float64(-1.0)``)."""
    value = scalar(value)
    return f"{type(value).__name__} {value!r}" if not isinstance(value, (numbers.Real, str, mpf)) else repr(value)


def check_pressure(pressure: object) -> str:
    if not isinstance(pressure, str) or pressure not in PRESSURES:
        raise ValueError(f"pressure must be one of {', '.join(map(repr, PRESSURES))}, got {show(pressure)}")
    return pressure


def check_dps(dps: object) -> int:
    value = scalar(dps)
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"dps must be an integer (decimal digits), got {show(dps)}")
    value = int(value)
    if value < 15:
        raise ValueError(f"dps must be >= 15 (below double precision there is no point), got {value}")
    return value


def parse_k(k: object) -> object:
    """Validate k (a real number, a decimal string or an mpf; k ≥ 0, +inf allowed); return it
    (NumPy scalars and 0-d arrays as the Python number they hold)."""
    k = scalar(k)
    if isinstance(k, bool) or not isinstance(k, (numbers.Real, str, mpf)):
        raise ValueError(f"k must be a real number (int, float, str or mpf), got {show(k)}")
    with mp.workdps(20):
        try:
            value = mp.mpf(k)
        except (ValueError, TypeError):
            raise ValueError(f"k must be a real number, got the string {k!r}") from None
        if mp.isnan(value):
            raise ValueError("k must not be NaN")
        if value < 0:
            raise ValueError(f"k must be >= 0 (the distance of the instantaneous centre), got {k!r}")
    return k

def parse_nonneg(name: str, value: object, positive: bool = False) -> mpf:
    """``value`` as an mpf at the working precision (call it inside ``mp.workdps``).

    Floats and ints are taken exactly (a binary64 value has 53 bits, the working precision more);
    a decimal string is rounded once, to the working precision, so "0.1" is one tenth to all the
    working digits and not the binary64 neighbour of 0.1; an mpf is rounded to the working
    precision; a Fraction is divided at it.  NumPy scalars and 0-d arrays are taken as the Python
    numbers they hold.
    """
    value = scalar(value)
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, str, mpf)):
        raise ValueError(f"{name} must be a real number, got {show(value)}")
    try:
        if isinstance(value, numbers.Rational) and not isinstance(value, numbers.Integral):
            x = mp.mpf(value.numerator) / value.denominator
        else:
            x = mp.mpf(value)
    except (ValueError, TypeError):
        raise ValueError(f"{name} must be a real number, got {type(value).__name__} {value!r}") from None
    if mp.isnan(x) or mp.isinf(x):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if x < 0 or (positive and x == 0):
        raise ValueError(f"{name} must be {'positive' if positive else '>= 0'}, got {value!r}")
    return x


def check_law(law: object) -> str:
    if not isinstance(law, str) or law not in ("exact", "pade"):
        raise ValueError(f"law must be 'exact' (eqs. (1.3), (1.5)) or 'pade' (the fits (1.4), (1.6)), "
                         f"got {law!r}")
    return law
