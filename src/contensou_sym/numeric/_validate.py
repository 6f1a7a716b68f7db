"""Input checking shared by the numeric functions (NumPy only).

Every public numeric function converts its arguments with :func:`as_float_array`, so bad input
fails early with a ``ValueError`` that names the argument and the broken rule, and results are
returned with :func:`restore` (a float for scalar input, an array otherwise).
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["as_float_array", "restore", "broadcast", "output_arrays"]


def as_float_array(name: str, value: Any, *, nonnegative: bool = False, positive: bool = False,
                   allow_inf: bool = True, last_dim: int | None = None,
                   check_values: bool = True) -> np.ndarray:
    """``value`` as a float64 array, or ``ValueError`` naming ``name``.

    Rejected: non-numeric or complex input, NaN, ±inf unless ``allow_inf``, negative values if
    ``nonnegative`` (or non-positive if ``positive``), and a last axis of length other than
    ``last_dim`` when given (e.g. ``last_dim=2`` for vectors of shape (..., 2)).
    ``check_values=False`` checks type and shape only (for kernels that test the values in
    their own pass and call this again, with the checks, only when something is wrong).

    >>> as_float_array("k", [0, 1, 2.5])
    array([0. , 1. , 2.5])
    >>> as_float_array("k", [1.0, -2.0], nonnegative=True)
    Traceback (most recent call last):
        ...
    ValueError: k must be non-negative, got min -2.0
    >>> as_float_array("v", [[1, 2, 3]], last_dim=2)
    Traceback (most recent call last):
        ...
    ValueError: v must have shape (..., 2), got shape (1, 3)
    """
    try:
        arr = np.asarray(value)
    except Exception as exc:  # ragged lists and the like
        raise ValueError(f"{name} must be a real number or array of real numbers: {exc}") from None
    if arr.dtype.kind == "b":
        raise ValueError(f"{name} must be a real number or array of real numbers, not a boolean")
    if arr.dtype == object or arr.dtype.kind not in "iuf":
        raise ValueError(f"{name} must be a real number or array of real numbers, got dtype {arr.dtype}")
    arr = arr.astype(np.float64, copy=False)
    if last_dim is not None and (arr.ndim == 0 or arr.shape[-1] != last_dim):
        raise ValueError(f"{name} must have shape (..., {last_dim}), got shape {arr.shape}")
    if not check_values:
        return arr
    if np.isnan(arr).any():
        raise ValueError(f"{name} must not be NaN")
    if not allow_inf and np.isinf(arr).any():
        raise ValueError(f"{name} must be finite")
    if positive and (arr <= 0).any():
        raise ValueError(f"{name} must be positive, got min {float(arr.min())!r}")
    if nonnegative and (arr < 0).any():
        raise ValueError(f"{name} must be non-negative, got min {float(arr.min())!r}")
    return arr


def broadcast(**arrays: np.ndarray) -> list[np.ndarray]:
    """np.broadcast_arrays with a ValueError naming the arguments that do not broadcast.

    >>> [a.shape for a in broadcast(mu=np.ones(3), u0=np.float64(1.0))]
    [(3,), (3,)]
    >>> broadcast(mu=np.ones(3), u0=np.ones(2))
    Traceback (most recent call last):
        ...
    ValueError: shapes do not broadcast: mu (3,), u0 (2,)
    """
    try:
        return list(np.broadcast_arrays(*arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{n} {np.shape(a)}" for n, a in arrays.items())
        raise ValueError(f"shapes do not broadcast: {shapes}") from None


def restore(result: np.ndarray, like: np.ndarray) -> np.ndarray | np.float64:
    """A float64 scalar when the input ``like`` was 0-d, else ``result`` unchanged.

    >>> x = restore(np.array([0.5]), 2.0)
    >>> type(x).__name__, float(x), restore(np.array([0.5]), np.array([2.0]))
    ('float64', 0.5, array([0.5]))
    """
    if np.ndim(like) == 0:
        return np.float64(np.asarray(result).reshape(()))
    return result


def output_arrays(out: Any, shape: tuple, nout: int) -> tuple[np.ndarray, ...]:
    """``out`` (NumPy's convention: an array, or a tuple of ``nout`` arrays, for a function of
    ``nout`` results) checked to be writeable float64 ndarrays of the result's ``shape``;
    ``ValueError`` naming ``out`` otherwise.

    >>> F, M = np.empty(3), np.empty(3)
    >>> [a is b for a, b in zip(output_arrays((F, M), (3,), 2), (F, M))]
    [True, True]
    >>> output_arrays(F, (3,), 1)[0] is F
    True
    >>> output_arrays(F, (3,), 2)
    Traceback (most recent call last):
        ...
    ValueError: out must be a tuple of 2 arrays (one per result), got 1
    >>> output_arrays(np.empty(3, dtype=np.float32), (3,), 1)
    Traceback (most recent call last):
        ...
    ValueError: out must have dtype float64, got float32
    >>> output_arrays(F.reshape(1, 3), (3,), 1)
    Traceback (most recent call last):
        ...
    ValueError: out must have the shape of the result (3,), got (1, 3)
    >>> F.flags.writeable = False
    >>> output_arrays(F, (3,), 1)
    Traceback (most recent call last):
        ...
    ValueError: out must be writeable
    """
    arrays = out if isinstance(out, tuple) else (out,)
    if len(arrays) != nout:
        raise ValueError(f"out must be a tuple of {nout} arrays (one per result), got {len(arrays)}")
    for a in arrays:
        if not isinstance(a, np.ndarray):
            raise ValueError(f"out must be a NumPy array (or a tuple of {nout}), got {type(a).__name__}")
        if a.dtype != np.float64:
            raise ValueError(f"out must have dtype float64, got {a.dtype}")
        if a.shape != tuple(shape):
            raise ValueError(f"out must have the shape of the result {tuple(shape)}, got {a.shape}")
        if not a.flags.writeable:
            raise ValueError("out must be writeable")
    return arrays
