"""The bad-input matrix: every public function against meaningless and odd input.

One table of cases, :data:`CASES`, drives both the tests and ``docs/bad_input.md``.  A case is a
function, its arguments, and what must happen:

* ``ValueError`` whose message names the argument (as a word) and shows plain numbers — never
  ``np.float64(...)`` (no ``"np."`` anywhere in the message).  The package has one rule for bad
  input, ``ValueError`` naming the argument; a wrong *type* (a string, None, a list where a
  scalar is required) is bad input too and gets the same ``ValueError``, not ``TypeError``;
* ``ok``: the call returns, with a check of the result — most often "the same as the float64
  call" (lists, ints, float32 and 0-d arrays must work exactly like float64), or "empty of the
  right shape" (empty arrays return empty arrays, unless the function is scalar-only).

Cases marked ``known`` are bugs in files owned by another engineer at the time of writing; they
run as strict xfails (so the fix shows up as a failure here: then drop the mark and regenerate).

Regenerate the table after editing the cases::

    .venv/bin/python tests/test_bad_input_matrix.py
"""

from __future__ import annotations

import importlib
import math
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "bad_input.md"
REWRITE = ".venv/bin/python tests/test_bad_input_matrix.py"


# ==================================================================== the case record ==========

@dataclass(frozen=True)
class Case:
    func: str                       # dotted path below contensou_sym, e.g. "numeric.force"
    args: tuple = ()
    kwargs: dict = field(default_factory=dict)
    arg: str = ""                   # the argument under test (named in the message on error)
    what: str = ""                  # the input, as shown in the table
    error: bool = True              # ValueError expected; else "ok" with ``check``
    check: Callable | None = None   # ok: check(result) -> bool (True: the result is right)
    expect: str = ""                # ok: what ``check`` asserts, for the table
    known: str = ""                 # a known bug (strict xfail), and where it has to be fixed
    column: str = ""                # the standard input this is (a column of the rendered matrix)

    @property
    def outcome(self) -> str:
        if self.error:
            return f"ValueError naming `{self.arg}`"
        return f"ok: {self.expect}"


def _resolve(path: str) -> Callable:
    mod, _, attr = path.rpartition(".")
    obj: Any = importlib.import_module(f"contensou_sym.{mod}")
    return getattr(obj, attr)


def show(value: Any) -> str:
    """The input as written in the table."""
    if isinstance(value, np.ndarray):
        if value.ndim == 0:
            return f"np.array({value.item()!r})" + ("" if value.dtype == np.float64 else f" ({value.dtype})")
        if value.size == 0:
            return f"np.empty({value.shape})"
        return f"array {value.shape}" + ("" if value.dtype == np.float64 else f" {value.dtype}")
    if isinstance(value, np.generic):
        return f"np.{type(value).__name__}({value.item()!r})"
    if isinstance(value, float) and math.isnan(value):
        return "nan"
    return repr(value)


# ==================================================================== result checks ============

def _leaves(result: Any) -> list:
    if isinstance(result, tuple):  # tuples and NamedTuples (Motion)
        return [x for r in result for x in _leaves(r)]
    return [result]


def _equal(a: Any, b: Any) -> bool:
    """Same value, shape and kind (scalar or array) — arrays, mpf, dataclasses and dicts alike."""
    if isinstance(a, tuple) or isinstance(b, tuple):
        return type(a) is type(b) and len(a) == len(b) and all(_equal(x, y) for x, y in zip(a, b))
    if isinstance(a, (np.ndarray, np.generic, float)) or isinstance(b, (np.ndarray, np.generic, float)):
        return (np.ndim(a) == np.ndim(b) and np.shape(a) == np.shape(b)
                and np.asarray(a).dtype == np.asarray(b).dtype and np.array_equal(a, b, equal_nan=True))
    return a == b


def same_as(func: str, *args: Any, **kwargs: Any) -> Callable:
    """Check: the result equals ``func(*args, **kwargs)`` (the float64 call)."""
    return lambda result: _equal(result, _resolve(func)(*args, **kwargs))


def empty(*shapes: tuple) -> Callable:
    """Check: every array of the result is float64 with the given shape (one shape for all)."""
    def check(result: Any) -> bool:
        leaves = _leaves(result)
        want = shapes * len(leaves) if len(shapes) == 1 else shapes
        return all(isinstance(x, np.ndarray) and x.dtype == np.float64 and x.shape == s
                   for x, s in zip(leaves, want)) and len(want) == len(leaves)
    return check


def finite_float64(result: Any) -> bool:
    """Check: every number of the result is a float64 and none is NaN."""
    return all(np.asarray(x).dtype == np.float64 and not np.isnan(x).any() for x in _leaves(result))


def equals(value: Any) -> Callable:
    return lambda result: all(np.all(np.asarray(x) == value) for x in _leaves(result))


# ==================================================================== case builders ============

CASES: list[Case] = []
NOT_A_NUMBER = ("abc", None, 1 + 2j)


def _call_args(names: list[str], good: dict, **over: Any) -> tuple:
    return tuple(over.get(n, good[n]) for n in names)


#: The standard inputs, the columns of the rendered matrix.
COLUMNS = ("−1", "0", "nan", "+inf", "−inf", "str", "None", "complex", "bool", "list", "int", "float32",
           "0-d", "empty")
#: What "works" means in a matrix cell; any other expectation is listed under the matrix.
PLAIN_OK = ("accepted", "accepted (any sign)", "accepted (the k = ∞ limit)", "same as float64",
            "same as float64 array", "same as float64 (a scalar)", "same as int", "empty, shape (0,)")


def column_of(value: Any) -> str:
    """The standard input ``value`` is, or "" (then the case is listed under the matrix)."""
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        return "bool" if value is True else ""
    if isinstance(value, np.ndarray):
        return "0-d" if value.ndim == 0 else ("empty" if value.size == 0 else "")
    if isinstance(value, np.floating):
        return "float32" if value.dtype == np.float32 else ""
    if isinstance(value, str):
        return "str" if value in ("abc", "nope", "x", "yes", "torque", "squared", "exact") else ""
    if value is None:
        return "None"
    if isinstance(value, complex):
        return "complex"
    if isinstance(value, list):
        return "list"
    if isinstance(value, float):
        return {-1.0: "−1", 0.0: "0", math.inf: "+inf", -math.inf: "−inf"}.get(value, "nan" if math.isnan(value) else "")
    if isinstance(value, (int, np.integer)):
        return {-1: "−1", 0: "0"}.get(int(value), "int")
    return ""


def add(func: str, args: tuple, arg: str, value: Any, *, kwargs: dict | None = None, ok: str = "",
        check: Callable | None = None, known: str = "", what: str | None = None) -> None:
    column = "" if what else column_of(value)
    if column == "int" and not ok:
        column = ""  # a refused int is refused for its value (dps = 14), not for being an int
    CASES.append(Case(func, args, dict(kwargs or {}), arg, what or f"{arg} = {show(value)}", error=not ok,
                      check=check, expect=ok, known=known, column=column))


def array_params(func: str, names: list[str], good: dict, rules: dict, *, kwargs: dict | None = None,
                 ints: dict | None = None, scalar_only: tuple = (), varied: list[str] | None = None,
                 empty_check: tuple[str, Callable] = ("empty, shape (0,)", empty((0,))),
                 inf_ok: str = "accepted (the k = ∞ limit)") -> None:
    """The standard rows for NumPy functions whose arguments broadcast.

    ``names`` are the positional arguments, ``good`` a valid value of each; the rows vary one
    argument of ``varied`` (default: all) at a time.  ``rules[name]`` is a set of: "neg"
    (negatives allowed), "zero" (0 allowed), "inf" (+inf allowed), "below1" (1.0 is outside the
    domain, so ``True`` is refused even where bool is taken as 1.0); ``inf_ok`` says what +inf gives
    where it is allowed.  Every argument gets −1, 0,
    nan, ±inf, non-numbers, True, a list, an int, a float32, a 0-d array and an empty array; the
    first two get shapes that do not broadcast.
    """
    kw = dict(kwargs or {})
    ints = ints or {}
    varied = names if varied is None else varied
    for n in varied:
        r = rules[n]
        base = float(good[n])

        def row(value, ok="", check=None, known="", what=None, _n=n):
            add(func, _call_args(names, good, **{_n: value}), _n, value, kwargs=kw, ok=ok, check=check,
                known=known, what=what)

        row(-1.0, *(("accepted (any sign)", finite_float64) if "neg" in r else ()))
        row(0.0, *(("accepted", finite_float64) if "zero" in r else ()))
        row(math.nan)
        row(math.inf, *((inf_ok, lambda res: all(not np.isnan(x).any() for x in _leaves(res)))
                        if "inf" in r else ()))
        row(-math.inf)
        for bad in NOT_A_NUMBER:
            row(bad)
        row(True)
        ref64 = _call_args(names, good)
        if n in scalar_only:
            row([base])
            row(np.empty(0))
        else:
            row([base], "same as float64 array", same_as(func, *_call_args(names, good, **{n: np.array([base])}), **kw))
            row(np.empty(0), *empty_check)
        if n in ints:
            row(ints[n], "same as float64", same_as(func, *_call_args(names, good, **{n: float(ints[n])}), **kw))
        row(np.float32(base), "same as float64", same_as(func, *ref64, **kw))
        row(np.array(base), "same as float64 (a scalar)", same_as(func, *ref64, **kw))
    arrays = [n for n in varied if n not in scalar_only]
    if len(arrays) >= 2:
        a, b = arrays[:2]
        value = {a: np.full(2, good[a]), b: np.full(3, good[b])}
        add(func, _call_args(names, good, **value), a, None, kwargs=kw,
            what=f"{a} shape (2,), {b} shape (3,)")


def choice_param(func: str, args: tuple, arg: str, bad: tuple, kwargs: dict | None = None, known: str = "") -> None:
    for value in bad:
        add(func, args, arg, value, kwargs={**(kwargs or {}), arg: value}, known=known)


BAD_NAMES = ("nope", None, ["force"], 1)
BAD_COUNTS = (-1, 1.5, "3", None, True, [1])


# ------------------------------------------------------------------ numeric: the friction law ---

for fn in ("force", "moment", "moment_about_ic", "friction", "force_pade", "moment_pade"):
    f = f"numeric.{fn}"
    array_params(f, ["k"], {"k": 0.5}, {"k": {"zero", "inf"}}, ints={"k": 2})
    add(f, (np.full((2, 3), 0.5),), "k", None, ok="shape (2, 3) kept", what="k shape (2, 3)",
        check=empty((2, 3)))
    add(f, ([[0.5], [1.0, 2.0]],), "k", None, what="k = ragged list [[0.5], [1.0, 2.0]]")
    add(f, ("0.5",), "k", "0.5")
    if fn in ("force", "moment", "moment_about_ic", "friction"):
        nout = 2 if fn == "friction" else 1
        buf = (lambda *shape, dtype=np.float64: tuple(np.empty(shape, dtype) for _ in range(nout))
               if nout == 2 else np.empty(shape, dtype))
        k3 = (np.full(3, 0.5),)
        add(f, k3, "out", None, kwargs={"out": buf(3)}, ok="the out array(s), filled", what="out of k's shape",
            check=lambda res, _n=nout: all(isinstance(x, np.ndarray) and x.shape == (3,) for x in _leaves(res)))
        add(f, k3, "out", None, kwargs={"out": buf(2)}, what="out shape (2,), k shape (3,)")
        add(f, k3, "out", None, kwargs={"out": buf(3, dtype=np.float32)}, what="out dtype float32")
        add(f, k3, "out", None, kwargs={"out": [0.0] * 3 if nout == 1 else ([0.0] * 3, [0.0] * 3)},
            what="out a list")
        ro = buf(3)
        for x in (ro if nout == 2 else (ro,)):
            x.flags.writeable = False
        add(f, k3, "out", None, kwargs={"out": ro}, what="out read-only")
        if nout == 2:
            add(f, k3, "out", None, kwargs={"out": np.empty(3)}, what="out one array (two results)")

# contact_friction(v, omega, eps, N, f): v (..., 2) any sign; omega any sign; eps > 0; N, f ≥ 0
CF = "numeric.contact_friction"
CF_GOOD = {"v": np.array([0.5, 0.25]), "omega": 0.5, "eps": 0.25, "N": 2.0, "f": 0.5}
CF_NAMES = ["v", "omega", "eps", "N", "f"]
array_params(CF, CF_NAMES, CF_GOOD, {"omega": {"neg", "zero"}, "eps": set(), "N": {"zero"}, "f": {"zero"}},
             ints={"N": 2}, varied=CF_NAMES[1:],
             empty_check=("empty: force (0, 2), moment (0,)", empty((0, 2), (0,))))
_cf = lambda **o: tuple(o.get(k, CF_GOOD[k]) for k in CF_NAMES)  # noqa: E731
add(CF, _cf(v=0.5), "v", 0.5, what="v = 0.5 (not a vector)")
add(CF, _cf(v=np.ones(3)), "v", None, what="v shape (3,)")
add(CF, _cf(v=np.ones((2, 3))), "v", None, what="v shape (2, 3)")
add(CF, _cf(v=np.array([math.nan, 0.0])), "v", None, what="v = [nan, 0.0]")
add(CF, _cf(v=np.array([math.inf, 0.0])), "v", None, what="v = [inf, 0.0]")
add(CF, _cf(v="abc"), "v", "abc")
add(CF, _cf(v=None), "v", None)
add(CF, _cf(v=np.array([1j, 0])), "v", None, what="v complex array (2,)")
add(CF, _cf(v=[[0.5, 0.25]]), "v", None, ok="same as float64 array", what="v = [[0.5, 0.25]]",
    check=same_as(CF, *_cf(v=np.array([[0.5, 0.25]]))))
add(CF, _cf(v=np.array([-0.5, -0.25])), "v", None, ok="accepted (any sign)", what="v = [-0.5, -0.25]",
    check=finite_float64)
add(CF, _cf(v=np.float32([0.5, 0.25])), "v", None, ok="same as float64", what="v float32 (2,)",
    check=same_as(CF, *_cf()))
add(CF, _cf(v=np.empty((0, 2))), "v", None, ok="empty: force (0, 2), moment (0,)", what="v = np.empty((0, 2))",
    check=empty((0, 2), (0,)))
add(CF, _cf(v=np.ones((3, 2)), omega=np.ones(2)), "v", None, what="v shape (3, 2), omega shape (2,)")
add(CF, _cf(v=np.zeros(2), omega=0.0), "omega", None, what="v = 0 and omega = 0 (at rest, at_rest='raise')")
add(CF, _cf(v=np.zeros(2), omega=0.0), "at_rest", None, kwargs={"at_rest": "zero"}, ok="zero force and moment",
    what="v = 0, omega = 0, at_rest='zero'", check=equals(0.0))
choice_param(CF, _cf(), "at_rest", ("nope", None, ["zero"]))
choice_param(CF, _cf(), "law", ("nope", None, ["pade"]))

# ------------------------------------------------------------------ numeric: law(tol) -----------

LAW = "numeric.law"
for value in (-1.0, 0.0, 1e-16, math.nan, *NOT_A_NUMBER, True, [1e-3], np.empty(0)):
    add(LAW, (value,), "tol", value)
add(LAW, (math.inf,), "tol", math.inf, ok="the cheapest law", check=lambda r: r.max_error < 1)
add(LAW, (1,), "tol", 1, ok="same as float64", check=same_as(LAW, 1.0))
add(LAW, (np.float32(2**-10),), "tol", np.float32(2**-10), ok="same as float64", check=same_as(LAW, 2.0**-10))
add(LAW, (np.array(2**-10),), "tol", np.array(2**-10), ok="same as float64", check=same_as(LAW, 2.0**-10))
for value in ("torque", None, ["force"]):
    add(LAW, (1e-3, value), "quantity", value)

# ------------------------------------------------------------------ numeric: the sphere ---------

SPHERE = {"mu": 0.25, "u0": 0.5, "v0": 0.75, "tau": 0.5}
SPHERE_RULES = {"mu": set(), "u0": {"zero"}, "v0": {"zero"}, "tau": {"zero"}}
SPHERE_INTS = {"mu": 1, "u0": 1, "v0": 2, "tau": 1}
for fn, names in (("stop_time", ["mu", "u0", "v0"]), ("trajectory", ["mu", "u0", "v0", "tau"]),
                  ("slip_distance", ["mu", "u0", "v0", "tau"])):
    f = f"numeric.{fn}"
    array_params(f, names, SPHERE, SPHERE_RULES, ints=SPHERE_INTS)
    add(f, _call_args(names, SPHERE, mu=2.0), "mu", 2.0)
    choice_param(f, _call_args(names, SPHERE), "law", ("nope", None, ["pade"], 3))
    add(f, _call_args(names, SPHERE, u0=np.empty(0)), "u0", np.empty(0), kwargs={"law": "pade"},
        ok="empty, shape (0,)", check=empty((0,)), what="u0 = np.empty((0,)), law='pade'")
    add(f, _call_args(names, SPHERE, u0=np.array(0.5)), "u0", None, kwargs={"law": "pade"},
        ok="same as float64 (a scalar)", check=same_as(f, *_call_args(names, SPHERE), law="pade"),
        what="u0 = np.array(0.5), law='pade'")
add("numeric.stop_time", (0.25, 0.0, 0.0), "u0", None, ok="0.0 (no slip)", check=equals(0.0),
    what="u0 = 0.0 and v0 = 0.0")

# motion(mu, state0, tau, R, law)
MOTION = "numeric.motion"
STATE = np.array([0.5, -0.25, 1.0, 0.75, 0.5, 0.0, 0.0])
array_params(MOTION, ["mu", "state0", "tau"], {"mu": 0.25, "state0": STATE, "tau": 0.5}, SPHERE_RULES,
             ints=SPHERE_INTS, varied=["mu", "tau"])
_m = lambda **o: (o.get("mu", 0.25), o.get("state0", STATE), o.get("tau", 0.5))  # noqa: E731
add(MOTION, _m(state0=STATE[:6]), "state0", None, what="state0 shape (6,)")
add(MOTION, _m(state0=0.5), "state0", 0.5, what="state0 = 0.5 (not a state)")
add(MOTION, _m(state0=np.where(np.arange(7) == 3, math.nan, STATE)), "state0", None, what="state0 with a nan")
add(MOTION, _m(state0=np.where(np.arange(7) == 3, math.inf, STATE)), "state0", None, what="state0 with an inf")
add(MOTION, _m(state0="abc"), "state0", "abc")
add(MOTION, _m(state0=None), "state0", None)
add(MOTION, _m(state0=list(STATE)), "state0", None, ok="same as float64", what="state0 = a list of 7 floats",
    check=same_as(MOTION, *_m()))
add(MOTION, _m(state0=STATE.astype(np.float32)), "state0", None, ok="finite float64", what="state0 float32 (7,)",
    check=finite_float64)
add(MOTION, _m(state0=np.empty((0, 7))), "state0", None, ok="empty, shape (0,)", what="state0 = np.empty((0, 7))",
    check=empty((0,)))
add(MOTION, _m(state0=np.tile(STATE, (3, 1)), tau=np.ones(2)), "state0", None,
    what="state0 shape (3, 7), tau shape (2,)")
add(MOTION, _m(mu=2.0), "mu", 2.0)
for value in (-1.0, 0.0, math.nan, math.inf, "abc", None, np.ones(2)):
    add(MOTION, _m(), "R", value, kwargs={"R": value})
add(MOTION, _m(), "R", 2, kwargs={"R": 2}, ok="same as float64", check=same_as(MOTION, *_m(), R=2.0))
add(MOTION, _m(), "R", np.array(2.0), kwargs={"R": np.array(2.0)}, ok="same as float64",
    check=same_as(MOTION, *_m(), R=2.0))
choice_param(MOTION, _m(), "law", ("nope", None, ["pade"]))

# orbit(mu, u0, v0, q): 0 ≤ q (≤ v0/u0 on the way to the end of slip)
ORBIT = "numeric.sphere.orbit"
array_params(ORBIT, ["mu", "u0", "v0", "q"], {"mu": 0.25, "u0": 1.0, "v0": 1.0, "q": 0.5},
             {"mu": set(), "u0": set(), "v0": set(), "q": {"zero"}}, ints={"mu": 1, "u0": 2, "v0": 1})
CASES[:] = [Case(c.func, c.args, c.kwargs, c.arg, c.what, c.error, c.check, "(0, 0), the end of the orbit",
                 c.known) if c.func == ORBIT and c.arg == "q" and c.what == "q = 0.0" else c for c in CASES]

# ------------------------------------------------------------------ numeric: the disk -----------

# disk_motion(kappa2, v0, omega0, t, *, radius, fg, pressure): scalars but t, which is any shape
DM = "numeric.disk_motion"
DM_NAMES = ["kappa2", "v0", "omega0", "t"]
DM_GOOD = {"kappa2": 0.375, "v0": 0.75, "omega0": 0.5, "t": 0.5}
array_params(DM, DM_NAMES, DM_GOOD, {"kappa2": set(), "v0": {"zero"}, "omega0": {"zero"}, "t": {"zero", "inf"}},
             ints={"kappa2": 1, "v0": 2, "omega0": 1, "t": 1}, scalar_only=("kappa2", "v0", "omega0"),
             empty_check=("empty, shape (0,)", lambda r: r.t.shape == r.v.shape == r.omega.shape == (0,)),
             inf_ok="accepted")
_dm = _call_args(DM_NAMES, DM_GOOD)
add(DM, _call_args(DM_NAMES, DM_GOOD, v0=0.0, omega0=0.0), "v0", None, what="v0 = 0.0 and omega0 = 0.0 (at rest)")
add(DM, _call_args(DM_NAMES, DM_GOOD, t=np.full((2, 3), 0.5)), "t", None, ok="shape (2, 3) kept",
    what="t shape (2, 3)", check=lambda r: r.v.shape == r.omega.shape == (2, 3))
for n in ("radius", "fg"):
    for value in (-1.0, 0.0, math.nan, math.inf, -math.inf, *NOT_A_NUMBER, True, [2.0], np.empty(0)):
        add(DM, _dm, n, value, kwargs={n: value})
    add(DM, _dm, n, 2, kwargs={n: 2}, ok="same as float64", check=same_as(DM, *_dm, **{n: 2.0}))
    add(DM, _dm, n, np.float32(2.0), kwargs={n: np.float32(2.0)}, ok="same as float64",
        check=same_as(DM, *_dm, **{n: 2.0}))
    add(DM, _dm, n, np.array(2.0), kwargs={n: np.array(2.0)}, ok="same as float64",
        check=same_as(DM, *_dm, **{n: 2.0}))
choice_param(DM, _dm, "pressure", ("nope", None, ["uniform"]))

DTR = "numeric.disk_terminal_ratio"
array_params(DTR, ["kappa2"], {"kappa2": 0.375}, {"kappa2": set()}, ints={"kappa2": 1}, scalar_only=("kappa2",))
choice_param(DTR, (0.375,), "pressure", ("nope", None, ["uniform"]))

# ------------------------------------------------------------------ numeric: small μ ------------

STA = "numeric.stop_time_asymptotic"
array_params(STA, ["mu", "u0", "v0"], SPHERE, SPHERE_RULES, ints=SPHERE_INTS)
add(STA, (0.25, 0.0, 0.0), "u0", None, what="u0 = 0.0 and v0 = 0.0 (no motion)")
add(STA, (2.0, 0.5, 0.75), "mu", 2.0)
for value in (-1, 3, *BAD_COUNTS):
    add(STA, (0.25, 0.5, 0.75), "order", value, kwargs={"order": value})
add(STA, (0.25, 0.5, 0.75), "order", np.int64(1), kwargs={"order": np.int64(1)}, ok="same as int",
    check=same_as(STA, 0.25, 0.5, 0.75, order=1))
add(STA, (0.25, 0.5, 0.75), "order", 2, kwargs={"order": 2, "law": "exact"}, what="order = 2, law = 'exact'")
choice_param(STA, (0.25, 0.5, 0.75), "law", ("nope", None, ["pade"]))

TA = "numeric.trajectory_asymptotic"
array_params(TA, ["mu", "u0", "v0", "tau"], SPHERE, SPHERE_RULES, ints=SPHERE_INTS,
             scalar_only=("mu", "u0", "v0"))
for value in (-1, 2, *BAD_COUNTS):
    add(TA, (0.25, 0.5, 0.75, 0.5), "order", value, kwargs={"order": value})
for value in ("yes", 1, None):
    add(TA, (0.25, 0.5, 0.75, 0.5), "log_v", value, kwargs={"log_v": value})
add(TA, (0.25, 0.5, 0.75, 0.5), "log_v", np.True_, kwargs={"log_v": np.True_}, ok="same as True",
    check=same_as(TA, 0.25, 0.5, 0.75, 0.5, log_v=True))

STEB = "numeric.stop_time_error_bound"
array_params(STEB, ["mu"], {"mu": 0.125}, {"mu": {"below1"}}, kwargs={"order": 1})
add(STEB, (0.5,), "mu", 0.5, kwargs={"order": 1})
for value in (3, *BAD_COUNTS):
    add(STEB, (0.125,), "order", value, kwargs={"order": value})

AL = "numeric.asymptotic_law"
for value in (-1.0, 0.0, math.nan, *NOT_A_NUMBER, True, [1e-3]):
    add(AL, (value, 0.125), "tol", value)
add(AL, (math.inf, 0.125), "tol", math.inf, ok="order 0", check=lambda r: r.order == 0)
add(AL, (np.array(2**-10), 0.125), "tol", np.array(2**-10), ok="same as float64", check=same_as(AL, 2**-10, 0.125))
for value in (-1.0, 0.0, 0.5, math.nan, math.inf, *NOT_A_NUMBER, True, [0.1]):
    add(AL, (1e-3, value), "mu_max", value)
add(AL, (1e-3, np.float32(0.125)), "mu_max", np.float32(0.125), ok="same as float64", check=same_as(AL, 1e-3, 0.125))

for f, arg in (("numeric.psi", "k0"), ("numeric.asymptotics.dilog_neg", "z")):
    array_params(f, [arg], {arg: 0.5}, {arg: {"zero"}}, ints={arg: 2})

SM = "numeric.slip_model"
for value in (-1.0, 0.0, 1e-14, math.nan, *NOT_A_NUMBER, True, [1e-3]):
    add(SM, (value, 0.05), "tol", value)
add(SM, (math.inf, 0.05), "tol", math.inf, ok="the cheapest model", check=lambda r: r.key == "order0")
add(SM, (np.array(2**-10), 0.05), "tol", np.array(2**-10), ok="same as float64", check=same_as(SM, 2**-10, 0.05))
for value in (-1.0, 0.0, 1.5, math.nan, math.inf, *NOT_A_NUMBER, True, [0.05]):
    add(SM, (1e-3, value), "mu_max", value)
add(SM, (1e-3, np.float32(0.125)), "mu_max", np.float32(0.125), ok="same as float64",
    check=same_as(SM, 1e-3, 0.125))
add(SM, (1e-3, 1), "mu_max", 1, ok="same as float64", check=same_as(SM, 1e-3, 1.0))
add("numeric.slip_model(1e-3, 0.05).stop_time", ("abc", 1.0, 1.0), "mu", "abc")
add("numeric.slip_model(1e-3, 0.05).stop_time", (0.1, 1.0, 1.0), "mu_max", 0.1, what="mu = 0.1 (above mu_max)")

# ------------------------------------------------------------------ reference (mpmath) ----------

for fn in ("force", "moment", "moment_about_ic", "transverse_force"):
    f = f"reference.{fn}"
    kw = {"dps": 15}
    values = (-1.0, math.nan, -math.inf, *NOT_A_NUMBER, True, [0.5], np.empty(0)) if fn == "force" else \
        (-1.0, math.nan, None)
    for value in values:
        add(f, (value,), "k", value, kwargs=kw)
    if fn == "force":
        add(f, (math.inf,), "k", math.inf, kwargs=kw, ok="1 (pure sliding)", check=lambda r: r == 1)
        add(f, ("0.5",), "k", "0.5", kwargs=kw, ok="a decimal string, exact", check=same_as(f, "0.5", dps=15))
        add(f, (2,), "k", 2, kwargs=kw, ok="same as float64", check=same_as(f, 2.0, dps=15))
        add(f, (np.int64(2),), "k", np.int64(2), kwargs=kw, ok="same as float64", check=same_as(f, 2.0, dps=15))
    add(f, (np.float32(0.5),), "k", np.float32(0.5), kwargs=kw, ok="same as float64", check=same_as(f, 0.5, dps=15))
    add(f, (np.array(0.5),), "k", np.array(0.5), kwargs=kw, ok="same as float64", check=same_as(f, 0.5, dps=15))
for value in (14, 0, -1, 15.0, "30", None, True, [30]):
    add("reference.force", (0.5,), "dps", value, kwargs={"dps": value})
    add("reference.normal_load", (), "dps", value, kwargs={"dps": value})
add("reference.force", (0.5,), "dps", np.int64(15), kwargs={"dps": np.int64(15)}, ok="same as int",
    check=same_as("reference.force", 0.5, dps=15))

REF_ST, REF_TR, REF_SD = "reference.stop_time", "reference.trajectory", "reference.slip_distance"
REF = {"mu": 0.5, "u0": 0.0, "v0": 1.0, "tau": 0.25}      # the pure-slip axis: elementary, fast
for f, names in ((REF_ST, ["mu", "u0", "v0"]), (REF_TR, ["mu", "u0", "v0", "tau"]),
                 (REF_SD, ["mu", "u0", "v0", "tau"])):
    kw = {"law": "pade", "dps": 15}
    for n in names:
        bad = [-1.0, math.nan, math.inf, -math.inf, *NOT_A_NUMBER, True, [0.5], np.empty(0)]
        if n == "mu":
            bad += [0.0, 2.0]
        for value in bad:
            add(f, _call_args(names, REF, **{n: value}), n, value, kwargs=kw)
        ref_args = _call_args(names, REF, **{n: float(REF[n])})
        add(f, _call_args(names, REF, **{n: np.float32(REF[n])}), n, np.float32(REF[n]), kwargs=kw,
            ok="same as float64", check=same_as(f, *ref_args, **kw))
        add(f, _call_args(names, REF, **{n: np.array(REF[n])}), n, np.array(REF[n]), kwargs=kw,
            ok="same as float64", check=same_as(f, *ref_args, **kw))
    add(f, _call_args(names, REF, mu="0.5"), "mu", "0.5", kwargs=kw, ok="a decimal string",
        check=same_as(f, *_call_args(names, REF), **kw))
    for value in ("nope", None, ["pade"]):
        add(f, _call_args(names, REF), "law", value, kwargs={"law": value, "dps": 15})
    for value in (14, "30", None, True):
        add(f, _call_args(names, REF), "dps", value, kwargs={"law": "pade", "dps": value})

# ------------------------------------------------------------------ symbolic --------------------

Q_ = "contact.Q"
for value in (-1, 1.5, "1", None, True, [1], 1j):
    add(Q_, (value,), "n", value)
add(Q_, (np.int64(1),), "n", np.int64(1), ok="same as int", check=same_as(Q_, 1))
for fn in ("quantity", "branches"):
    for value in BAD_NAMES:
        add(f"contact.{fn}", (value,), "quantity", value)

for fn, count in (("one_sided_limits", "order"), ("jump", "order"), ("series_at_zero", "n"),
                  ("series_at_infinity", "n")):
    f = f"analysis.{fn}"
    for value in BAD_NAMES:
        add(f, (value, 2), "quantity", value)
    for value in (-1, 0, 1.5, "3", None, True, [1]):
        if value == 0 and count == "order":
            continue  # order 0 is the value itself
        add(f, ("force", value), count, value)
    add(f, ("force", np.int64(2)), count, np.int64(2), ok="same as int", check=same_as(f, "force", 2))
for fn in ("smoothness_class", "leading_singular_term", "singularity_explanation", "general_term_at_infinity",
           "mpmath_branches"):
    for value in BAD_NAMES:
        add(f"analysis.{fn}", (value,), "quantity", value)

PADE = "pade.exact_value"
for value in BAD_NAMES:
    add(PADE, (value, 0.5), "quantity", value)
for value in (-1.0, math.nan, math.inf, *NOT_A_NUMBER, True, [0.5]):
    add(PADE, ("force", value), "kk", value)
add(PADE, ("force", np.float32(0.5)), "kk", np.float32(0.5), ok="same as float64",
    check=same_as(PADE, "force", 0.5))
add(PADE, ("force", np.array(0.5)), "kk", np.array(0.5), ok="same as float64", check=same_as(PADE, "force", 0.5))
add(PADE, ("force", "0.5"), "kk", "0.5", ok="a decimal string", check=lambda r: abs(r - 0.5522330836388308) < 1e-15)
for value in (0, -1, 1.5, "30", None, True):
    add(PADE, ("force", 0.5), "dps", value, kwargs={"dps": value})
add(PADE, ("force", 0.5), "derivative", "yes", kwargs={"derivative": "yes"})
add(PADE, ("force", 0.5), "dps", np.int64(30), kwargs={"dps": np.int64(30)}, ok="same as int",
    check=same_as(PADE, "force", 0.5, dps=30))
for f in ("pade.error_report", "pade.preserved_properties"):
    for value in ("abc", None, 1.5):
        add(f, (value, "force"), "approx", value)
    for value in BAD_NAMES:
        add(f, ("<force_pade()>", value), "quantity", value)
for value in ("squared", None, ["rel"]):
    add("pade.error_report", ("<force_pade()>", "force", value), "kind", value)
for value in (1, 0, -1, 1.5, None):
    add("pade.error_report", ("<force_pade()>", "force"), "n", value, kwargs={"n": value})
for value in (0, -1, 1.5, "30", None, True, [30]):
    add("pade.error_report", ("<force_pade()>", "force"), "dps", value, kwargs={"dps": value})
    add("pade.paper_fit_errors", (value,), "dps", value)

for fn in ("friction_force", "pivot_moment", "friction_torque", "newton_euler", "slip_equations",
           "reduced_system"):
    for value in ("exact", None, ["pade"], 1):
        add(f"sphere.{fn}", (value,), "law", value)

# (the arguments are checked before the ~10 s derivation of the integrands, so these are cheap)
for n, bad in (("mu", ("abc", None, 0.0, -1.0, 2.0, math.nan, math.inf)), ("u0", (-1.0, math.nan, math.inf)),
               ("v0", (-1.0, math.inf, "abc"))):
    for value in bad:
        add("similarity.law_stop_time", _call_args(["mu", "u0", "v0"], {"mu": 0.05, "u0": 1.0, "v0": 1.0},
                                                   **{n: value}), n, value, kwargs={"dps": 15})
add("similarity.law_stop_time", (0.05, 1.0, 1.0), "law", "nope", kwargs={"law": "nope", "dps": 15})

ASYM = "asymptotics"
for fn, arg, allowed in (("composite", "order", (0, 1)), ("stop_time_matched", "terms", (1, 2, 3)),
                         ("stop_time_from_exact", "terms", (1, 2, 3)), ("stop_time_asymptotic", "order", (0, 1, 2))):
    f = f"{ASYM}.{fn}"
    for value in (min(allowed) - 1, max(allowed) + 1, *BAD_COUNTS):
        add(f, (value,), arg, value)
for fn in ("law_stop_time_terms",):
    for value in ("nope", None, ["pade"], 1):
        add(f"{ASYM}.{fn}", (value,), "law", value)
PSI = f"{ASYM}.psi"
for value in (-1.0, math.nan, math.inf, *NOT_A_NUMBER, True, [0.5]):
    add(PSI, (value,), "k0", value, kwargs={"law": "pade", "dps": 15})
add(PSI, (np.float32(0.5),), "k0", np.float32(0.5), kwargs={"law": "pade", "dps": 15}, ok="same as float64",
    check=same_as(PSI, 0.5, law="pade", dps=15))
for value in ("nope", None, ["pade"]):
    add(PSI, (0.5,), "law", value, kwargs={"law": value})
    add(f"{ASYM}.psi_large_k0", (), "law", value, kwargs={"law": value})
for value in (0, -1, "30", None, True, 1.5):
    add(PSI, (0.5,), "dps", value, kwargs={"law": "pade", "dps": value})
    add(f"{ASYM}.psi_large_k0", (), "dps", value, kwargs={"law": "pade", "dps": value})
for value in (1, 0, -1, "x", None, True, 1.5):
    add(f"{ASYM}.psi_chebyshev", (), "n", value, kwargs={"n": value})
RST = "derive.slip_time_quadrature.reference_stop_time"
for n, bad in (("mu", (-1.0, 0.0, 2.0, math.nan, math.inf, "abc", None, [0.05])),
               ("u0", (-1.0, math.nan, math.inf, None)), ("v0", (-1.0, math.nan, math.inf, "abc"))):
    for value in bad:
        add(RST, _call_args(["mu", "u0", "v0"], {"mu": 0.05, "u0": 1.0, "v0": 1.0}, **{n: value}), n, value,
            kwargs={"dps": 15})
add(RST, (0.05, 0.0, 0.0), "u0", None, kwargs={"dps": 15}, what="u0 = 0.0 and v0 = 0.0 (no motion)")
for value in ("nope", None, ["pade"]):
    add(RST, (0.05, 1.0, 1.0), "law", value, kwargs={"law": value, "dps": 15})
for value in (0, "30", None):
    add(RST, (0.05, 1.0, 1.0), "dps", value, kwargs={"dps": value})
for fn in ("orbit_functions", "stop_time_identity"):
    for value in ("abc", True, [1]):
        add(f"{ASYM}.{fn}", (value,), "F", value)
    add(f"{ASYM}.{fn}", ("<mu*k>",), "F", None, what="F = mu*k (not a function of k alone)")

for value in ("nope", None, 1):
    add("paper.errata", (value,), "names", value)
add("paper.errata", (["section1"],), "names", ["section1"])


# ==================================================================== the tests ================

def _ids(cases: list[Case]) -> list[str]:
    seen: dict[str, int] = {}
    out = []
    for c in cases:
        base = re.sub(r"\s+", " ", f"{c.func}[{c.what}]")
        seen[base] = seen.get(base, 0) + 1
        out.append(base if seen[base] == 1 else f"{base}#{seen[base]}")
    return out


def _materialise(value: Any) -> Any:
    """Placeholders for arguments that need the package (built at test time, not at import)."""
    if value == "<force_pade()>":  # (1.4) typed in: deriving it here would cost seconds
        import sympy as sp
        from contensou_sym.symbols import k
        return 3 * sp.pi * k / (8 + 3 * sp.pi * k)
    if value == "<mu*k>":
        from contensou_sym.symbols import k, mu
        return mu * k
    return value


def _target(path: str) -> Callable:
    if path.startswith("numeric.slip_model(1e-3, 0.05)."):
        return getattr(_resolve("numeric.slip_model")(1e-3, 0.05), path.rsplit(".", 1)[1])
    return _resolve(path)


def _param(c: Case, i: str):
    marks = [pytest.mark.xfail(strict=True, reason=c.known)] if c.known else []
    return pytest.param(c, id=i, marks=marks)


@pytest.mark.parametrize("case", [_param(c, i) for c, i in zip(CASES, _ids(CASES))])
def test_bad_input(case: Case) -> None:
    func = _target(case.func)
    args = tuple(_materialise(a) if isinstance(a, str) else a for a in case.args)
    if case.error:
        with pytest.raises(ValueError) as info:
            func(*args, **case.kwargs)
        msg = str(info.value)
        assert re.search(rf"(?<![\w.]){re.escape(case.arg)}(?!\w)", msg), f"{case.arg!r} not named in: {msg}"
        assert "np." not in msg, f"NumPy repr in the message: {msg}"
        assert type(info.value) is ValueError or issubclass(type(info.value), ValueError)
    else:
        result = func(*args, **case.kwargs)
        assert case.check is not None and case.check(result), f"unexpected result {result!r}"


# ==================================================================== docs/bad_input.md ========

HEADER = """# Bad input

Generated from the case table of `tests/test_bad_input_matrix.py` (`{rewrite}` rewrites this
file; a test fails when it is stale).

**The rule.** Input outside a function's domain raises `ValueError` whose message names the
argument and the rule it breaks, with plain numbers (`got min -1.0`, never `np.float64(-1.0)`).
A wrong type (a string, `None`, a complex number, a list where a scalar is required) is bad input
too and raises the same `ValueError`, never `TypeError`.  `bool` is not a number.

**What always works.** NumPy functions (`contensou_sym.numeric`) take Python and NumPy numbers,
lists, float32, integers and 0-d arrays exactly as the float64 value (a 0-d input gives a float64
scalar); arguments broadcast (shapes that do not broadcast: `ValueError` naming them); an empty
array gives empty results of the broadcast shape.  Scalar parameters (`tol`, `mu_max`, `order`,
`dps`, counts) take Python or NumPy scalars and 0-d arrays.  mpmath functions (`reference`,
`pade.exact_value`, `asymptotics.psi`, …) are scalar-only and also take decimal strings (`"0.05"`,
exact at the working precision) and mpf.  Integer arguments must be integers (`2.0` is refused).

**Domains in short.** k, k0, z ≥ 0 (k = +inf allowed in the friction law: pure sliding);
0 < mu ≤ 1 (mu ≤ 0.3 for `stop_time_error_bound`/`asymptotic_law`); u0, v0, tau, q ≥ 0 and finite;
eps > 0, N, f ≥ 0; NaN never.  `stop_time(mu, 0, 0)` is 0 (nothing slips), while
`stop_time_asymptotic` and `reference_stop_time` refuse u0 = v0 = 0 (documented there).
`tol = inf` in `law`, `slip_model`, `asymptotic_law` asks for the cheapest method.

**Reading the matrix.** One row per function and argument, the other arguments valid; a column
per standard input: −1, 0, nan, ±inf, a non-numeric string, `None`, a complex number, `True`, a
list `[x]`, a Python int, a NumPy float32, a 0-d array, an empty array.  ✗ = `ValueError` naming
the argument; ✓ = works: the same result as the float64 call (list, int, float32, 0-d), an empty
result of the right shape (empty), a float64 result without NaN (−1, 0, ±inf in the domain);
✓* = works, with the result given under the matrix.  Empty cells are not in the matrix (e.g. no
list for a scalar `dps`).  Every other case (shapes, domains, names) is listed under the matrix.
"bug n" marks a known bug: a strict xfail, listed at the end (in files owned by another engineer
when the matrix was written, with where the fix belongs).
"""


def render(cases: list[Case] | None = None) -> str:
    """docs/bad_input.md: per module, the matrix of standard inputs, then every other case."""
    cases = CASES if cases is None else cases
    lines = [HEADER.format(rewrite=REWRITE)]
    bugs: dict[str, int] = {}
    groups: dict[str, list[Case]] = {}
    for c in cases:
        if c.known:
            bugs.setdefault(c.known, len(bugs) + 1)
        groups.setdefault(_module(c), []).append(c)

    def cell(c: Case) -> str:
        mark = "✗" if c.error else ("✓" if c.expect in PLAIN_OK else "✓*")
        return mark + (f" bug {bugs[c.known]}" if c.known else "")

    def esc(text: str) -> str:
        return text.replace("|", "\\|")

    for module, rows in groups.items():
        grid: dict[tuple[str, str], dict[str, Case]] = {}
        other: list[Case] = []
        for c in rows:
            key = (_function(c), c.arg)
            if c.column and c.column not in grid.get(key, {}):
                grid.setdefault(key, {})[c.column] = c
                if not (c.error or c.expect in PLAIN_OK):
                    other.append(c)  # ✓* in the matrix, what it gives below
            else:
                other.append(c)
        lines += [f"## `{module}`", ""]
        if grid:
            lines += ["| function | argument | " + " | ".join(COLUMNS) + " |",
                      "|---|---|" + "---|" * len(COLUMNS)]
            for (fn, arg), cells in grid.items():
                lines.append(f"| `{fn}` | `{arg}` | " + " | ".join(cell(cells[col]) if col in cells else ""
                                                                   for col in COLUMNS) + " |")
            lines.append("")
        if other:
            lines += ["| function | argument | input | expected |", "|---|---|---|---|"]
            for c in other:
                head, _, rest = c.what.partition(" = ")
                what = rest if head == c.arg and " = " not in rest else c.what
                outcome = c.outcome + (f" (bug {bugs[c.known]})" if c.known else "")
                lines.append(f"| `{_function(c)}` | `{c.arg}` | {esc(what)} | {esc(outcome)} |")
            lines.append("")
    if bugs:
        lines += ["## Known bugs", ""]
        lines += [f"{n}. {esc(text)}" for text, n in bugs.items()]
        lines.append("")
    counts = (len(cases), sum(c.error for c in cases), sum(not c.error for c in cases), sum(bool(c.known) for c in cases))
    lines.append("%d cases: %d must raise, %d must work; %d are known bugs (strict xfail)." % counts)
    return "\n".join(lines) + "\n"


def _module(c: Case) -> str:
    return "numeric" if c.func.startswith("numeric.slip_model(") else c.func.rsplit(".", 1)[0]


def _function(c: Case) -> str:
    return "slip_model(…).stop_time" if c.func.startswith("numeric.slip_model(") else c.func.rsplit(".", 1)[1]


def test_docs_table_is_current() -> None:
    text = DOC.read_text(encoding="utf-8") if DOC.exists() else ""
    assert text == render(), f"docs/bad_input.md is stale: run `{REWRITE}`"


if __name__ == "__main__":
    DOC.parent.mkdir(exist_ok=True)
    DOC.write_text(render(), encoding="utf-8")
    print(f"wrote {DOC.relative_to(ROOT)} ({len(CASES)} cases)")
    sys.exit(0)
