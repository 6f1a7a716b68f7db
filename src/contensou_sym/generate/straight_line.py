"""Straight-line float64 programs, printed as compiled Python (numba), NumPy and C99 from one tree.

A kernel piece is a list of assignments ``name = expression`` over float64 values (:class:`Program`),
each expression a tree of binary operations (+ − × ÷), square roots, ``min``/``max``, comparisons,
selections and the exact product error a·b − fl(a·b).  The tree fixes the order of every
operation, so the three printers give the same roundings:

* :func:`scalar_lines`: Python for a numba loop body (``min``, ``math.sqrt``, ``a if c else b``,
  the product error by one fused multiply-add, ``_kernels.product_error``);
* :func:`array_lines`: NumPy on whole arrays (``numpy.minimum``, ``numpy.where``, the product
  error by Dekker's splitting, ``_kernels.dekker_product_error``: the same exact value);
* :func:`c_lines`: C99 (``fmin``, ``sqrt``, ``c ? a : b``, ``fma(a, b, -(a*b))``), constants as
  hexadecimal literals (exact).

Every operation is one IEEE-754 operation rounded to nearest in all three (no contraction of
a·b + c into an fma: numba's default, C with ``-ffp-contract=off``), so a program gives the same
numbers bit for bit in each; constants are printed so that they round-trip exactly.  Python's
operators build the trees: ``(kc - 1.0) * (kc + 1.0)`` is a product of two differences.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence, Union

__all__ = ["Node", "Var", "Const", "Coef", "coefficient_table", "tables", "table_lines", "c_table_lines", "Bin", "Call", "Compare", "Where", "Program", "var", "const", "sqrt", "minimum",
           "maximum", "product_error", "where", "horner", "horner2", "scalar_lines", "array_lines", "c_lines",
           "operation_count", "specialize", "expand", "log", "CALLS"]


class Node:
    """An expression over float64 values; Python's operators build the tree, a number operand
    becoming a :class:`Const`, and the tree fixes the association:

    >>> x = var("x")
    >>> isinstance((x - 1.0) * (x + 1.0), Node), scalar_expr((x - 1.0) * (x + 1.0))
    (True, '(x - 1.0) * (x + 1.0)')
    >>> scalar_expr(x - (x - 1.0)), scalar_expr((x - x) - 1.0), scalar_expr(1 / x)
    ('x - (x - 1.0)', '(x - x) - 1.0', '1.0 / x')
    """

    def _bin(self, op: str, other: "Operand", swap: bool = False) -> "Bin":
        o = lift(other)
        return Bin(op, o, self) if swap else Bin(op, self, o)

    def __add__(self, other): return self._bin("+", other)
    def __radd__(self, other): return self._bin("+", other, True)
    def __sub__(self, other): return self._bin("-", other)
    def __rsub__(self, other): return self._bin("-", other, True)
    def __mul__(self, other): return self._bin("*", other)
    def __rmul__(self, other): return self._bin("*", other, True)
    def __truediv__(self, other): return self._bin("/", other)
    def __rtruediv__(self, other): return self._bin("/", other, True)
    def __le__(self, other): return Compare("<=", self, lift(other))
    def __lt__(self, other): return Compare("<", self, lift(other))
    def __ge__(self, other): return Compare(">=", self, lift(other))
    def __gt__(self, other): return Compare(">", self, lift(other))


Operand = Union[Node, float, int]


@dataclass(frozen=True, eq=False)
class Var(Node):
    """A float64 input or a name assigned earlier in the program.

    >>> Var("k"), scalar_expr(Var("k") * 2.0)
    (Var(name='k'), 'k * 2.0')
    """

    name: str


@dataclass(frozen=True, eq=False)
class Const(Node):
    """A float64 constant, printed so that it round-trips exactly (``repr``; a C99 hex literal).

    >>> c_expr(Const(0.1)), float.fromhex(c_expr(Const(0.1))) == 0.1
    ('0x1.999999999999ap-4', True)
    >>> c_expr(Const(-2.0)), scalar_expr(Const(-2.0))            # a negative constant is parenthesized
    ('(-2.0)', '(-2.0)')
    """

    value: float


@dataclass(frozen=True, eq=False)
class Coef(Const):
    """Entry ``index`` of the coefficient table ``table`` (a float64 constant): printed as
    ``table[index]``, so that an approximation's coefficients are written once, in its table
    (:func:`table_lines`, :func:`c_table_lines`), however many kernels evaluate it.  Every
    analysis sees the :class:`Const` it is.

    >>> c = coefficient_table("P_DEMO", (0.5, -0.25))
    >>> scalar_expr(c[0] + var("x") * c[1]), c_expr(c[1]), c[1].value
    ('P_DEMO[0] + (x * P_DEMO[1])', 'P_DEMO[1]', -0.25)
    """

    table: str = ""
    index: int = 0


def coefficient_table(name: str, values: Sequence[float]) -> tuple[Coef, ...]:
    """The entries of the table ``name`` holding ``values`` (float64, in order), as :class:`Coef`
    nodes.

    >>> [scalar_expr(c) for c in coefficient_table("T", (1.0, 2.0))]
    ['T[0]', 'T[1]']
    """
    return tuple(Coef(float(v), name, i) for i, v in enumerate(values))


@dataclass(frozen=True, eq=False)
class Bin(Node):
    """One IEEE-754 operation ``a op b``, op in + − × ÷; an operand that is itself a :class:`Bin`
    is printed in parentheses, so the text fixes the order whatever the language's precedence.

    >>> e = Bin("+", Var("x"), Bin("*", Var("y"), Const(2.0)))
    >>> e == Var("x") + Var("y") * 2.0, scalar_expr(e)            # eq=False: nodes compare by identity
    (False, 'x + (y * 2.0)')
    """

    op: str  # "+", "-", "*", "/"
    a: Node
    b: Node


#: functions a program may call: name → number of arguments
CALLS = {"sqrt": 1, "min": 2, "max": 2, "product_error": 2, "log": 1}


@dataclass(frozen=True, eq=False)
class Call(Node):
    """A call of one of :data:`CALLS` (``sqrt``, ``min``, ``max``, ``product_error``, ``log``).

    >>> Call("sqrt", (Var("x"),)), c_expr(Call("min", (Var("x"), Const(1.0))))
    (Call(fn='sqrt', args=(Var(name='x'),)), 'fmin(x, 1.0)')
    """

    fn: str
    args: tuple[Node, ...]


@dataclass(frozen=True, eq=False)
class Compare(Node):
    """A comparison ``a op b`` (op in <=, <, >=, >), the condition of a :class:`Where`.

    >>> x = Var("x")
    >>> x < 1, scalar_expr(x >= 0.5)
    (Compare(op='<', a=Var(name='x'), b=Const(value=1.0)), 'x >= 0.5')
    """

    op: str  # "<=", "<", ">=", ">"
    a: Node
    b: Node


@dataclass(frozen=True, eq=False)
class Where(Node):
    """``a`` where ``cond`` holds, else ``b`` (both are evaluated: no branch).

    >>> x = Var("x")
    >>> w = Where(x < 1.0, x, Const(1.0))
    >>> scalar_expr(w), array_expr(w), c_expr(w)
    ('(x if x < 1.0 else 1.0)', 'numpy.where(x < 1.0, x, 1.0)', '((x < 1.0) ? x : 1.0)')
    """

    cond: Compare
    a: Node
    b: Node


def lift(x: Operand) -> Node:
    if isinstance(x, Node):
        return x
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return Const(float(x))
    raise TypeError(f"not an operand: {x!r}")


def var(name: str) -> Var:
    """The variable ``name``.

    >>> var("k")
    Var(name='k')
    """
    return Var(name)


def const(x: float) -> Const:
    """The constant float(x).

    >>> const(3), const(0.5)
    (Const(value=3.0), Const(value=0.5))
    """
    return Const(float(x))


def sqrt(a: Operand) -> Call:
    """The correctly rounded square root of a.

    >>> k = var("k")
    >>> e = sqrt((k - 1.0) * (k + 1.0))                           # S = sqrt((k − 1)(k + 1))
    >>> scalar_expr(e), array_expr(e), c_expr(e)
    ('math.sqrt((k - 1.0) * (k + 1.0))', 'numpy.sqrt((k - 1.0) * (k + 1.0))', 'sqrt((k - 1.0) * (k + 1.0))')
    """
    return Call("sqrt", (lift(a),))


def minimum(a: Operand, b: Operand) -> Call:
    """min(a, b) (exact: one of its operands).

    >>> scalar_expr(minimum(var("k"), 1)), array_expr(minimum(var("k"), 1)), c_expr(minimum(var("k"), 1))
    ('min(k, 1.0)', 'numpy.minimum(k, 1.0)', 'fmin(k, 1.0)')
    """
    return Call("min", (lift(a), lift(b)))


def maximum(a: Operand, b: Operand) -> Call:
    """max(a, b) (exact: one of its operands).

    >>> scalar_expr(maximum(var("k"), 1)), array_expr(maximum(var("k"), 1)), c_expr(maximum(var("k"), 1))
    ('max(k, 1.0)', 'numpy.maximum(k, 1.0)', 'fmax(k, 1.0)')
    """
    return Call("max", (lift(a), lift(b)))


def log(a: Operand) -> Call:
    """ln a: a macro, expanded into a straight-line program (:func:`expand`) before printing.

    >>> log(var("m1"))
    Call(fn='log', args=(Var(name='m1'),))
    >>> scalar_expr(log(var("m1")))                # no printer knows it: expand it first
    Traceback (most recent call last):
        ...
    KeyError: 'log'
    """
    return Call("log", (lift(a),))


def product_error(a: Operand, b: Operand) -> Call:
    """a·b − fl(a·b), exactly.

    For a = b = 1 + 2⁻³⁰, a·b = 1 + 2⁻²⁹ + 2⁻⁶⁰ rounds to 1 + 2⁻²⁹: the error is 2⁻⁶⁰ (the NumPy
    line, by Dekker's splitting):

    >>> body = [("e", product_error(var("a"), var("b")))]
    >>> scalar_lines(body), c_lines(body)
    (['e = product_error(a, b)'], ['const double e = fma(a, b, -(a * b));'])
    >>> import numpy
    >>> from contensou_sym.numeric._kernels import dekker_product_error
    >>> env = {"numpy": numpy, "dekker_product_error": dekker_product_error, "a": 1 + 2.0**-30, "b": 1 + 2.0**-30}
    >>> exec("\\n".join(array_lines(body)), env)
    >>> env["e"] == 2.0**-60
    True
    """
    return Call("product_error", (lift(a), lift(b)))


def where(cond: Compare, a: Operand, b: Operand) -> Where:
    """The selection ``a if cond else b`` (:class:`Where`), numbers lifted to constants.

    >>> x = var("x")
    >>> c_expr(where(x < 2.0**-32, x * 2.0**32, x))                # an exact scaling (logarithm)
    '((x < 0x1.0000000000000p-32) ? x * 4294967296.0 : x)'
    """
    return Where(cond, lift(a), lift(b))


def horner(coeffs: Sequence, x: Node) -> Node:
    """c_0 + x·(c_1 + x·(… + x·c_n)): one multiply, then one add, per coefficient (x·1 is x);
    a coefficient is a float or a node (e.g. a selection between two constants).

    >>> x = var("x")
    >>> scalar_expr(horner([1.0, 2.0, 3.0], x))                  # 1 + 2x + 3x²
    '1.0 + (x * (2.0 + (x * 3.0)))'
    >>> scalar_expr(horner([1.0, 1.0, 0.5], x)), scalar_expr(horner([1.0, 1.0, 1.0], x))   # x·1 is x
    ('1.0 + (x * (1.0 + (x * 0.5)))', '1.0 + (x * (1.0 + x))')
    """
    out: Node = lift(coeffs[-1])
    for c in reversed(coeffs[:-1]):
        step = x if isinstance(out, Const) and out.value == 1.0 else x * out
        out = lift(c) + step
    return out


def horner2(coeffs: Sequence[float], z: Node, w: Node) -> tuple[Node, Node | None]:
    """(E(w), O(w)) with P(z) = E(z²) + z·O(z²), w = z²: two Horner chains of half the length (the
    latency of one chain bounds a vectorised loop, not the count of operations).

    >>> E, O = horner2([1.0, 2.0, 3.0, 4.0, 5.0], var("z"), var("w"))   # 1 + 3w + 5w², 2 + 4w
    >>> scalar_expr(E), scalar_expr(O)
    ('1.0 + (w * (3.0 + (w * 5.0)))', '2.0 + (w * 4.0)')
    >>> horner2([1.0], var("z"), var("w"))[1] is None
    True
    """
    even, odd = list(coeffs[0::2]), list(coeffs[1::2])
    return horner(even, w), (horner(odd, w) if odd else None)


@dataclass(frozen=True)
class Program:
    """Assignments in order (name, expression); ``outputs`` are names assigned or inputs.

    The k > 1 branch's S = sqrt((k − 1)(k + 1)) of kc = max(k, 1):

    >>> k, kc = var("k"), var("kc")
    >>> prog = Program(("k",), (("kc", maximum(k, 1.0)), ("S", sqrt((kc - 1.0) * (kc + 1.0)))), ("S",))
    >>> prog.names(), scalar_lines(prog.body)
    (['kc', 'S'], ['kc = max(k, 1.0)', 'S = math.sqrt((kc - 1.0) * (kc + 1.0))'])
    """

    inputs: tuple[str, ...]
    body: tuple[tuple[str, Node], ...]
    outputs: tuple[str, ...]

    def names(self) -> list[str]:
        return [n for n, _ in self.body]


def specialize(program: Program, ranges: dict[str, tuple[float, float]]) -> Program:
    """The program for inputs known to lie in ``ranges`` (closed intervals of exact floats): every
    ``min``/``max`` and selection that the ranges decide is replaced by the operand it returns
    (the same value, bit for bit), names that become copies are substituted, and assignments no
    output needs are dropped.  A NumPy twin so evaluates only what its own inputs need (and
    nothing that would overflow on another piece's inputs).

    >>> k, kc = var("k"), var("kc")
    >>> prog = Program(("k",), (("kc", maximum(k, 1.0)), ("S", sqrt((kc - 1.0) * (kc + 1.0)))), ("S",))
    >>> scalar_lines(specialize(prog, {"k": (2.0, 3.0)}).body)      # max(k, 1) is k there
    ['S = math.sqrt((k - 1.0) * (k + 1.0))']
    >>> sel = Program(("k",), (("a", k * 2.0), ("b", k + 1.0), ("y", where(k <= 1.0, var("a"), var("b")))), ("y",))
    >>> low = specialize(sel, {"k": (2.0, 3.0)})                   # the branch decided: y is b, a dropped
    >>> scalar_lines(low.body), low.outputs
    (['b = k + 1.0'], ('b',))
    >>> len(specialize(sel, {"k": (0.5, 2.0)}).body)                # undecided: all kept
    3
    """
    known: dict[str, tuple[float, float]] = dict(ranges)
    alias: dict[str, Node] = {}

    def rng(e: Node) -> tuple[float, float] | None:
        if isinstance(e, Const):
            return e.value, e.value
        if isinstance(e, Var):
            return known.get(e.name)
        return None

    def decide(c: Compare) -> bool | None:
        a, b = rng(c.a), rng(c.b)
        if a is None or b is None:
            return None
        if c.op == "<=":
            return True if a[1] <= b[0] else False if a[0] > b[1] else None
        if c.op == "<":
            return True if a[1] < b[0] else False if a[0] >= b[1] else None
        if c.op == ">=":
            return True if a[0] >= b[1] else False if a[1] < b[0] else None
        return True if a[0] > b[1] else False if a[1] <= b[0] else None

    def walk(e: Node) -> Node:
        if isinstance(e, Var):
            return alias.get(e.name, e)
        if isinstance(e, Const):
            return e
        if isinstance(e, Bin):
            return Bin(e.op, walk(e.a), walk(e.b))
        if isinstance(e, Compare):
            return Compare(e.op, walk(e.a), walk(e.b))
        if isinstance(e, Call):
            args = tuple(walk(x) for x in e.args)
            if e.fn in ("min", "max"):
                ra, rb = rng(args[0]), rng(args[1])
                if ra is not None and rb is not None:
                    first = ra[1] <= rb[0] if e.fn == "min" else ra[0] >= rb[1]
                    second = rb[1] <= ra[0] if e.fn == "min" else rb[0] >= ra[1]
                    if first or second:
                        return args[0] if first else args[1]
            return Call(e.fn, args)
        if isinstance(e, Where):
            cond = walk(e.cond)
            d = decide(cond)
            if d is not None:
                return walk(e.a) if d else walk(e.b)
            return Where(cond, walk(e.a), walk(e.b))
        raise TypeError(f"not a node: {e!r}")

    body = []
    for name, e in program.body:
        new = walk(e)
        if isinstance(new, (Var, Const)):
            alias[name] = new
            r = rng(new)
            if r is not None:
                known[name] = r
            continue
        if isinstance(new, Call) and new.fn in ("min", "max"):
            ra, rb = rng(new.args[0]), rng(new.args[1])
            if ra is not None and rb is not None:
                pick = min if new.fn == "min" else max
                known[name] = (pick(ra[0], rb[0]), pick(ra[1], rb[1]))
        body.append((name, new))
    outputs = []
    for o in program.outputs:
        a = alias.get(o)
        if a is not None and not isinstance(a, Var):
            body.append((o, a))
            a = None
        outputs.append(a.name if isinstance(a, Var) else o)
    needed = set(outputs)
    kept = []
    for name, e in reversed(body):
        if name in needed:
            kept.append((name, e))
            needed |= _names(e)
    return Program(program.inputs, tuple(reversed(kept)), tuple(outputs))


def expand(program: Program, macros: dict) -> Program:
    """The program with every call of a macro (``macros[name](argument, tag) -> (statements,
    result)``, e.g. ``log``) replaced by its statements, placed before the assignment that uses
    it; each expansion gets its own tag.

    A macro that squares its argument (``logarithm.log_statements`` is the package's):

    >>> square = lambda a, tag: ([(f"{tag}_sq", a * a)], Var(f"{tag}_sq"))
    >>> p = Program(("x",), (("y", Call("square", (var("x"),)) + Call("square", (var("x") + 1.0,))),), ("y",))
    >>> scalar_lines(expand(p, {"square": square}).body)
    ['square1_sq = x * x', 'square2_sq = (x + 1.0) * (x + 1.0)', 'y = square1_sq + square2_sq']
    """
    body: list[tuple[str, Node]] = []
    count = [0]

    def walk(e: Node) -> Node:
        if isinstance(e, (Var, Const)):
            return e
        if isinstance(e, Bin):
            return Bin(e.op, walk(e.a), walk(e.b))
        if isinstance(e, Compare):
            return Compare(e.op, walk(e.a), walk(e.b))
        if isinstance(e, Where):
            return Where(walk(e.cond), walk(e.a), walk(e.b))
        if isinstance(e, Call):
            args = tuple(walk(x) for x in e.args)
            if e.fn in macros:
                count[0] += 1
                stmts, result = macros[e.fn](*args, f"{e.fn}{count[0]}")
                body.extend(stmts)
                return result
            return Call(e.fn, args)
        raise TypeError(f"not a node: {e!r}")

    for name, e in program.body:
        new = walk(e)
        body.append((name, new))
    return Program(program.inputs, tuple(body), program.outputs)


def _names(e: Node) -> set[str]:
    if isinstance(e, Var):
        return {e.name}
    if isinstance(e, Const):
        return set()
    if isinstance(e, (Bin, Compare)):
        return _names(e.a) | _names(e.b)
    if isinstance(e, Call):
        return set().union(*(_names(x) for x in e.args))
    if isinstance(e, Where):
        return _names(e.cond) | _names(e.a) | _names(e.b)
    raise TypeError(f"not a node: {e!r}")


# ------------------------------------------------------------------ printers --------------------

_PREC = {"+": 1, "-": 1, "*": 2, "/": 2}


def _python_float(x: float) -> str:
    if math.isinf(x):
        return "math.inf" if x > 0 else "-math.inf"
    return repr(x)


def _c_float(x: float) -> str:
    if math.isinf(x):
        return "INFINITY" if x > 0 else "-INFINITY"
    if x == int(x) and abs(x) < 2**53:
        return f"{int(x)}.0"
    return x.hex()


class _Printer:
    float_text = staticmethod(_python_float)
    calls: dict = {}

    def __init__(self, suffix: str = "", renamed: Iterable[str] = ()) -> None:
        self.suffix = suffix
        self.renamed = frozenset(renamed)

    def name(self, n: str) -> str:
        return n + self.suffix if n in self.renamed else n

    def expr(self, e: Node) -> str:
        if isinstance(e, Var):
            return self.name(e.name)
        if isinstance(e, Coef):
            return f"{e.table}[{e.index}]"
        if isinstance(e, Const):
            s = self.float_text(e.value)
            return f"({s})" if s.startswith("-") else s
        if isinstance(e, Bin):
            # every operand of a binary operation that is itself one is parenthesized: the printed
            # text fixes the association whatever the language's precedence rules
            a, b = (f"({self.expr(x)})" if isinstance(x, Bin) else self.expr(x) for x in (e.a, e.b))
            return f"{a} {e.op} {b}"
        if isinstance(e, Call):
            return self.calls[e.fn].format(*(self.expr(x) for x in e.args))
        if isinstance(e, Compare):
            return f"{self.expr(e.a)} {e.op} {self.expr(e.b)}"
        if isinstance(e, Where):
            return self.where(self.expr(e.cond), self.expr(e.a), self.expr(e.b))
        raise TypeError(f"not a node: {e!r}")

    def where(self, c: str, a: str, b: str) -> str:
        raise NotImplementedError

    def assign(self, name: str, text: str) -> str:
        return f"{self.name(name)} = {text}"


class _Scalar(_Printer):
    calls = {"sqrt": "math.sqrt({})", "min": "min({}, {})", "max": "max({}, {})",
             "product_error": "product_error({}, {})"}

    def where(self, c, a, b):
        return f"({a} if {c} else {b})"


class _Array(_Printer):
    calls = {"sqrt": "numpy.sqrt({})", "min": "numpy.minimum({}, {})", "max": "numpy.maximum({}, {})",
             "product_error": "dekker_product_error({}, {})"}

    def where(self, c, a, b):
        return f"numpy.where({c}, {a}, {b})"


class _C(_Printer):
    float_text = staticmethod(_c_float)
    calls = {"sqrt": "sqrt({})", "min": "fmin({}, {})", "max": "fmax({}, {})",
             "product_error": "fma({0}, {1}, -({0} * {1}))"}

    def where(self, c, a, b):
        return f"(({c}) ? {a} : {b})"

    def assign(self, name, text):
        return f"const double {self.name(name)} = {text};"


def _lines(printer: _Printer, body: Sequence[tuple[str, Node]], indent: str) -> list[str]:
    return [indent + printer.assign(n, printer.expr(e)) for n, e in body]


def scalar_lines(body: Sequence[tuple[str, Node]], indent: str = "", suffix: str = "",
                 renamed: Iterable[str] = ()) -> list[str]:
    """The assignments as Python for a numba loop (names in ``renamed`` get ``suffix``).

    >>> body = [("kc", maximum(var("k"), 1.0)), ("S", sqrt((var("kc") - 1.0) * (var("kc") + 1.0)))]
    >>> scalar_lines(body, indent="    ", suffix="_1", renamed=("kc",))
    ['    kc_1 = max(k, 1.0)', '    S = math.sqrt((kc_1 - 1.0) * (kc_1 + 1.0))']

    Run at k = 17/8, every operation exact: (9/8)(25/8) = 225/64, S = 15/8:

    >>> env = {"math": math, "k": 2.125}
    >>> exec("\\n".join(scalar_lines(body)), env)
    >>> env["S"]
    1.875
    """
    return _lines(_Scalar(suffix, renamed), body, indent)


def scalar_expr(e: Node) -> str:
    return _Scalar().expr(e)


def array_lines(body: Sequence[tuple[str, Node]], indent: str = "") -> list[str]:
    """The assignments as NumPy on arrays.

    >>> body = [("kc", maximum(var("k"), 1.0)), ("S", sqrt((var("kc") - 1.0) * (var("kc") + 1.0)))]
    >>> array_lines(body)
    ['kc = numpy.maximum(k, 1.0)', 'S = numpy.sqrt((kc - 1.0) * (kc + 1.0))']
    >>> import numpy
    >>> env = {"numpy": numpy, "k": numpy.array([0.5, 1.25, 2.125])}    # S = 0, 3/4, 15/8, exactly
    >>> exec("\\n".join(array_lines(body)), env)
    >>> env["S"].tolist()
    [0.0, 0.75, 1.875]
    """
    return _lines(_Array(), body, indent)


def array_expr(e: Node) -> str:
    return _Array().expr(e)


def c_lines(body: Sequence[tuple[str, Node]], indent: str = "") -> list[str]:
    """The assignments as C99 declarations (``const double``), constants as exact hex literals.

    >>> body = [("kc", maximum(var("k"), 1.0)), ("r", 1.0 / (2.0 * var("kc") + 0.1))]
    >>> c_lines(body, indent="  ")
    ['  const double kc = fmax(k, 1.0);', '  const double r = 1.0 / ((2.0 * kc) + 0x1.999999999999ap-4);']
    """
    return _lines(_C(), body, indent)


def c_expr(e: Node) -> str:
    return _C().expr(e)


def tables(bodies: Iterable[Sequence[tuple[str, Node]]]) -> dict[str, tuple[float, ...]]:
    """{table name: its values} of every :class:`Coef` in the assignments of ``bodies``, in order of
    first use; a table must be used consistently (one value per index) and whole (no index
    missing), else ``ValueError``.

    >>> c = coefficient_table("P", (3.0, 2.0, 1.0))
    >>> tables([[("y", c[0] + var("x") * (c[1] + var("x") * c[2]))], [("u", c[2] * var("x"))]])
    {'P': (3.0, 2.0, 1.0)}
    >>> tables([[("y", c[0] + c[2])]])
    Traceback (most recent call last):
        ...
    ValueError: coefficient table P: index 1 unused
    """
    found: dict[str, dict[int, float]] = {}

    def visit(e: Node) -> None:
        if isinstance(e, Coef):
            entries = found.setdefault(e.table, {})
            if entries.setdefault(e.index, e.value) != e.value:
                raise ValueError(f"coefficient table {e.table}: two values at index {e.index}")
        for child in _children(e):
            visit(child)

    for body in bodies:
        for _, e in body:
            visit(e)
    out = {}
    for name, entries in found.items():
        missing = sorted(set(range(max(entries) + 1)) - set(entries))
        if missing:
            raise ValueError(f"coefficient table {name}: index {missing[0]} unused")
        out[name] = tuple(entries[i] for i in range(len(entries)))
    return out


def _table_text(tabs: dict[str, tuple[float, ...]], notes: dict[str, str] | None, note: str, head: str,
                entry, tail: str) -> list[str]:
    lines = []
    for name, values in tabs.items():
        if notes and name in notes:
            lines.append(note.format(notes[name]))
        lines += [head.format(name=name, n=len(values))] + [f"    {entry(v)}," for v in values] + [tail]
    return lines


def table_lines(tabs: dict[str, tuple[float, ...]], notes: dict[str, str] | None = None) -> list[str]:
    """Python: one tuple per table (numba reads a global tuple as a constant), its note above it.

    >>> print("\\n".join(table_lines({"P": (0.5, -0.1)}, {"P": "P(z) = 0.5 - 0.1 z"})))
    # P(z) = 0.5 - 0.1 z
    P = (
        0.5,
        -0.1,
    )
    """
    return _table_text(tabs, notes, "# {}", "{name} = (", _python_float, ")")


def c_table_lines(tabs: dict[str, tuple[float, ...]], notes: dict[str, str] | None = None) -> list[str]:
    """C99: one ``static const double`` array per table, exact hexadecimal literals.

    >>> print("\\n".join(c_table_lines({"P": (0.5, -0.1)}, {"P": "P(z) = 0.5 - 0.1 z"})))
    /* P(z) = 0.5 - 0.1 z */
    static const double P[2] = {
        0x1.0000000000000p-1,
        -0x1.999999999999ap-4,
    };
    """
    return _table_text(tabs, notes, "/* {} */", "static const double {name}[{n}] = {{", float.hex, "};")


def _children(e: Node) -> tuple[Node, ...]:
    if isinstance(e, (Bin, Compare)):
        return (e.a, e.b)
    if isinstance(e, Call):
        return e.args
    if isinstance(e, Where):
        return (e.cond, e.a, e.b)
    return ()


def operation_count(body: Sequence[tuple[str, Node]]) -> dict[str, int]:
    """Operations by kind (``+``, ``*``, ``/``, ``sqrt``, ...; − counts as +) in the assignments.

    t = 3S/(2k + S), S = sqrt((k − 1)(k + 1)) (:mod:`contensou_sym.derive.hertz_fits`): one square
    root and one division:

    >>> k, S = var("k"), var("S")
    >>> body = [("S", sqrt((k - 1.0) * (k + 1.0))), ("t", 3.0 * S / (2.0 * k + S))]
    >>> operation_count(body)
    {'sqrt': 1, '*': 3, '+': 3, '/': 1}
    >>> operation_count([("y", where(k < 1.0, k, 1.0))])
    {'select': 1, 'compare': 1}
    """
    out: dict[str, int] = {}

    def visit(e: Node) -> None:
        if isinstance(e, Bin):
            key = "+" if e.op == "-" else e.op
            out[key] = out.get(key, 0) + 1
            visit(e.a)
            visit(e.b)
        elif isinstance(e, Call):
            out[e.fn] = out.get(e.fn, 0) + 1
            for x in e.args:
                visit(x)
        elif isinstance(e, (Compare, Where)):
            key = "compare" if isinstance(e, Compare) else "select"
            out[key] = out.get(key, 0) + 1
            for x in ((e.a, e.b) if isinstance(e, Compare) else (e.cond, e.a, e.b)):
                visit(x)

    for _, e in body:
        visit(e)
    return out
