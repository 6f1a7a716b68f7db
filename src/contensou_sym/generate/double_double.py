"""Double-double arithmetic printed as NumPy code: the error-free transformations of Dekker and
Knuth as one template of helpers, and an emitter that prints a SymPy expression tree as calls of
them (the uniform-pressure law near k = 1, :mod:`.uniform_kernels`).

Each operation takes the helper for its operands' kinds: a *double* is k or a constant that
float64 holds exactly (its low part an exact 0, folded away), a *double-double* a pair (hi, lo);
every helper is the general one with the zero low parts written out, so it computes the same
numbers.  A product of a double, or of a normalized double-double, by a power of two is exact and
is written as two multiplications.
"""

from __future__ import annotations

from dataclasses import dataclass
from string import Template

import sympy as sp

from ..derive.calculus import DerivationError
from ..derive.symbols import k

__all__ = ["dd_lines", "numpy_dd_helpers"]


def _is_power_of_two(c: float) -> bool:
    m, _ = __import__("math").frexp(abs(c))
    return c != 0 and m == 0.5


@dataclass(frozen=True)
class _DD:
    """A value in the double-double code: ``lo`` is ``None`` for a plain double (``hi`` is then a
    variable or a literal, its low part an exact 0, folded away); ``normal`` says that
    fl(hi + lo) = hi (an output of a fast two-sum), so that a power-of-two scaling is exact."""

    hi: str
    lo: str | None
    normal: bool = True


def _dd_values(exprs: list[sp.Expr], indent: str, array: bool = False, tag: str = "d",
               suffix: str = "", inputs: dict | None = None) -> tuple[list[str], list[_DD]]:
    """Code evaluating ``exprs`` (in k and the double-double ``inputs``) in double-double, sharing
    common subexpressions; returns (lines, the results as :class:`_DD`).  Every name it reads or
    writes ends in ``suffix``.

    Operands whose low part is an exact zero (k, constants that float64 holds exactly) are
    plain doubles, and each operation takes the helper for its kinds of operands
    (``_two_sum``, ``_dd_add_d``, ``_two_prod``, ``_dd_mul_d``, ``_dd_div_d``, ``_d_div_dd``):
    the general helper with the zero low parts written out computes the same numbers (each
    dropped term is an exact ±0 added to another term; only the sign of a zero low part can
    differ).  A product by a power of two of a double, or of a normalized double-double, is exact
    and is written as two multiplications.
    ``inputs`` maps further symbols to the names of double-double variables the code receives
    (``{E: "E"}`` reads ``Eh``, ``El``)."""
    lines: list[str] = []
    memo: dict = {sym: _DD(f"{name}h", f"{name}l") for sym, name in (inputs or {}).items()}
    counter = [0]
    pre = "_np" if array else ""

    def new() -> str:
        counter[0] += 1
        return f"{tag}{counter[0]}{suffix}"

    def put(call: str) -> _DD:
        name = new()
        lines.append(f"{indent}{name}h, {name}l = {call}")
        return _DD(f"{name}h", f"{name}l")

    def full(v: _DD) -> str:
        return f"{v.hi}, {v.lo if v.lo is not None else '0.0'}"

    def const(v: _DD) -> float | None:
        try:
            return float(v.hi) if v.lo is None else None
        except ValueError:
            return None

    def by_kinds(a: _DD, b: _DD, two: str, mixed: str, general: str) -> _DD:
        """A commutative operation by its operands' kinds: ``two`` doubles, a double-double and a
        double (``mixed``, the double-double first), or two double-doubles (``general``)."""
        if a.lo is None and b.lo is None:
            return put(f"{pre}_{two}({a.hi}, {b.hi})")
        if a.lo is None:
            a, b = b, a
        if b.lo is None:
            return put(f"{pre}_{mixed}({a.hi}, {a.lo}, {b.hi})")
        return put(f"{pre}_{general}({full(a)}, {full(b)})")

    def add(a: _DD, b: _DD) -> _DD:
        return by_kinds(a, b, "two_sum", "dd_add_d", "dd_add")

    def mul(a: _DD, b: _DD) -> _DD:
        for c, other in ((const(a), b), (const(b), a)):
            if c is not None and _is_power_of_two(c) and (other.lo is None or other.normal):
                name = new()
                lo = f"{c!r}*{other.lo}" if other.lo is not None else None
                if lo is None:
                    lines.append(f"{indent}{name}h = {c!r}*{other.hi}")
                    return _DD(f"{name}h", None)
                lines.append(f"{indent}{name}h, {name}l = {c!r}*{other.hi}, {lo}")
                return _DD(f"{name}h", f"{name}l")
        return by_kinds(a, b, "two_prod", "dd_mul_d", "dd_mul")

    def div(a: _DD, b: _DD) -> _DD:
        if b.lo is None and a.lo is not None:
            return put(f"{pre}_dd_div_d({a.hi}, {a.lo}, {b.hi})")
        if a.lo is None and b.lo is not None:
            return put(f"{pre}_d_div_dd({a.hi}, {b.hi}, {b.lo})")
        return put(f"{pre}_dd_div({full(a)}, {full(b)})")

    def emit(e: sp.Expr) -> _DD:
        if e in memo:
            return memo[e]
        if isinstance(e, sp.UnevaluatedExpr):
            v = emit(e.args[0])
        elif e == k:
            v = _DD(f"k{suffix}", None)
        elif e.is_number:
            hi = float(sp.N(e, 40))
            lo = float(sp.N(e - sp.Rational(hi), 40))
            if lo == 0.0:
                v = _DD(repr(hi), None)
            else:
                name = new()
                lines.append(f"{indent}{name}h, {name}l = {hi!r}, {lo!r}")
                v = _DD(f"{name}h", f"{name}l")
        elif isinstance(e, (sp.Add, sp.Mul)):
            args = list(e.args)
            if isinstance(e, sp.Mul):
                dens = [a.base for a in args if isinstance(a, sp.Pow) and a.exp == -1]
                args = [a for a in args if not (isinstance(a, sp.Pow) and a.exp == -1)]
            else:
                dens = []
            op = add if isinstance(e, sp.Add) else mul
            v = emit(args[0])
            for a in args[1:]:
                v = op(v, emit(a))
            for d in dens:
                v = div(v, emit(d))
        elif isinstance(e, sp.Pow) and e.exp.is_Integer and e.exp > 0:
            base = emit(e.base)
            v = base
            for _ in range(int(e.exp) - 1):
                v = mul(v, base)
        elif isinstance(e, sp.Pow) and e.exp == -1:
            return emit(sp.Mul(1, e, evaluate=False))
        else:
            raise DerivationError(f"no double-double rule for {e!r}")
        memo[e] = v
        return v

    return lines, [emit(e) for e in exprs]


# double-double arithmetic (Dekker, Knuth) as one template: ``$p`` prefixes every helper name,
# ``$jit`` is the decorator line (compiled path) or empty (NumPy path), ``$product_error`` the
# exact a·b − fl(a·b): one fused multiply-add (compiled) or Dekker's splitting (NumPy); both give
# the same exact value, so the two paths give the same numbers.
_DD_TEMPLATE = Template('''
# $title: error-free transformations, which give the same
# exact values with or without FMA, so the compiled and the NumPy paths give the same numbers;
# valid for |values| < 1e300
${jit}def ${p}_two_prod(a, b):
    return a*b, $product_error(a, b)


${jit}def ${p}_tp_lo(a, b):
    return ${p}_two_prod(a, b)[1]


${jit}def ${p}_ts_lo(a, b):
    s = a + b
    bb = s - a
    return (a - (s - bb)) + (b - bb)


${jit}def ${p}_fast_two_sum(a, b):
    s = a + b
    return s, b - (s - a)


${jit}def ${p}_two_sum(a, b):
    s = a + b
    bb = s - a
    return s, (a - (s - bb)) + (b - bb)


${jit}def ${p}_dd_add_d(ah, al, b):
    s = ah + b
    bb = s - ah
    e = (ah - (s - bb)) + (b - bb)
    return ${p}_fast_two_sum(s, e + al)


${jit}def ${p}_dd_mul_d(ah, al, b):
    p, e = ${p}_two_prod(ah, b)
    return ${p}_fast_two_sum(p, e + al*b)


${jit}def ${p}_dd_div_d(ah, al, b):
    q = ah/b
    p, e = ${p}_two_prod(q, b)
    return ${p}_fast_two_sum(q, (((ah - p) - e) + al)/b)


${jit}def ${p}_d_div_dd(a, bh, bl):
    q = a/bh
    p, e = ${p}_two_prod(q, bh)
    return ${p}_fast_two_sum(q, (((a - p) - e) - q*bl)/bh)


${jit}def ${p}_dd_add(ah, al, bh, bl):
    s = ah + bh
    bb = s - ah
    e = (ah - (s - bb)) + (bh - bb)
    return ${p}_fast_two_sum(s, e + (al + bl))


${jit}def ${p}_dd_mul(ah, al, bh, bl):
    p, e = ${p}_two_prod(ah, bh)
    return ${p}_fast_two_sum(p, e + (ah*bl + al*bh))


${jit}def ${p}_dd_div(ah, al, bh, bl):
    q = ah/bh
    p, e = ${p}_two_prod(q, bh)
    return ${p}_fast_two_sum(q, (((ah - p) - e) + al - q*bl)/bh)


${jit}def ${p}_dd_sqrt(ah, al):
    s = numpy.sqrt(ah)
    p, e = ${p}_two_prod(s, s)
    return ${p}_fast_two_sum(s, (((ah - p) - e) + al)/(2.0*s))
''')


def dd_lines(exprs: list[sp.Expr], inputs: dict, indent: str = "    ") -> tuple[list[str], list[str]]:
    """NumPy double-double code for ``exprs`` in k and the double-double ``inputs`` (symbol →
    variable name): (lines, names of the hi and lo parts ``[(hi, lo), …]``) — the expression trees
    printed once, each operation by the helper for its operands' kinds."""
    lines, values = _dd_values(exprs, indent, array=True, tag="u", inputs=inputs)
    return lines, [(v.hi, v.lo if v.lo is not None else "0.0") for v in values]


def numpy_dd_helpers() -> str:
    """The NumPy double-double helpers (``_np_two_prod``, ``_np_dd_add``, …; Dekker's splitting for
    the exact product error), as text for a generated module."""
    return _DD_TEMPLATE.substitute(title="double-double arithmetic (Dekker, Knuth)", jit="", p="_np",
                                   product_error="dekker_product_error")
