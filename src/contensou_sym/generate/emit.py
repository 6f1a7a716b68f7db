"""Float64 code printed from the stable forms: pieces, printers, double-double, file text.

Each piece of :func:`pieces` is a SymPy expression tree in k and a few helper variables
(:func:`_common`: k², 1 − k², S = sqrt((k − 1)(k + 1)), θ* = 2 atan(1/(k + S)), z = 1/k², the
error-free parts of k²).  The trees are printed once by SymPy's code printers (the ``math``
printer for the scalar kernels that numba compiles, the NumPy printer for the array path); a
:class:`DoubleDouble` node is expanded into error-free-transformation calls by :func:`_dd_block`.
A :class:`Block` (statements, then the values) is the unit the kernel templates assemble, so no
printed code is parsed again.  :func:`build_friction_module` is the text of
``numeric/_generated.py`` (registered in :mod:`contensou_sym.codegen`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from string import Template
from typing import Callable

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from ..derive import pade
from .stable_forms import PADE_BIG, TARGET_ULP, Z_CLIP_K, PolyForm, RewriteError, economized, far_clip_holds, inner_form, near_end, near_form, pade_far_bound, plain_error_bound, series_form, series_segments
from ..derive.symbols import S_root as S
from ..derive.symbols import k
from ..derive.symbols import theta_star as T
from ..derive.symbols import x_horner as x

__all__ = ["Piece", "pieces", "npieces_of", "FUNCTIONS", "build_friction_module", "dd_lines", "numpy_dd_import"]


# ============================================================ pieces and code ===================

@dataclass(frozen=True)
class Piece:
    """One piece of the evaluation: k in (lo, hi]; ``expr`` uses k and the symbols S, T, z."""

    hi: sp.Expr
    expr: sp.Expr
    note: str


def poly_code(form: PolyForm) -> sp.Expr:
    v = {"k2": sp.Symbol("k2"), "w_in": sp.Symbol("w_in"), "w_out": sp.Symbol("w_out")}[form.var]
    # the constant multiplies last, so that a subnormal k is not flushed by c·k first
    return sp.Mul(form.const, sp.UnevaluatedExpr(k**form.j * form.horner(v)), evaluate=False)


@lru_cache(maxsize=None)
def pieces(name: str) -> tuple[Piece, ...]:
    """The pieces of ``name``: k ≤ 1, (1, k_c], then the series segments, the last up to ∞."""
    inner = inner_form(name)
    near = near_form(name)
    bound = plain_error_bound(inner)
    compensate = bound > TARGET_ULP
    out = [Piece(sp.Integer(1), _compensated_poly_code(inner) if compensate else poly_code(inner),
                 f"k <= 1: {inner.var} Horner form, condition number {inner.cond:.3g}; "
                 f"plain error bound {bound:.2f} ulp" + (", so compensated" if compensate else "")),
           Piece(near_end(name), DoubleDouble(poly_code(near.A) * T + poly_code(near.B) * S),
                 f"1 < k <= {near_end(name)} (k_c = {near.k_c}): A(k) theta* + B(k) S, A, B >= 0, "
                 "in double-double")]
    segs = series_segments(name)
    if not far_clip_holds(name):
        raise RewriteError(f"{name}: the series is not exactly 1 in float64 beyond Z_CLIP_K = {Z_CLIP_K}")
    for i, (k_lo, N) in enumerate(segs):
        hi = segs[i + 1][0] if i + 1 < len(segs) else sp.oo
        coeffs, err, NT = economized(name, k_lo, hi)
        out.append(Piece(hi, series_form(name, N, coeffs),
                         f"k > {k_lo}: the series in z = 1/k^2 to {NT} terms (tail bound), "
                         f"economized to degree {len(coeffs)} in z; error <= {float(err):.3g}"))
    return tuple(out)


def _is_exact(c: sp.Expr) -> bool:
    """A rational that float64 holds exactly (small dyadic)."""
    return c.is_Rational and abs(c.p) < 2**53 and (c.q & (c.q - 1)) == 0


def _const(c: sp.Expr) -> sp.Expr:
    if _is_exact(c):
        return c if c.is_Integer else sp.Float(float(c), 17)
    return sp.Float(float(sp.N(c, 40)), 17)



def _integer_division(a: sp.Expr) -> bool:
    """Is ``a`` the factor 1/n of an exact division by an integer n (series_form's 1/c_0)?"""
    return (isinstance(a, sp.Pow) and a.exp == -1 and isinstance(a.base, sp.UnevaluatedExpr)
            and a.base.args[0].is_Integer)

def floatify(expr: sp.Expr) -> sp.Expr:
    """Replace each constant factor/term by the float64 nearest to its exact value (integers
    and small dyadic rationals are kept exact; exponents are left alone)."""
    if expr.is_number:
        return _const(expr)
    if isinstance(expr, (sp.Add, sp.Mul)):
        # a division by an exact integer, Pow(UnevaluatedExpr(n), -1), is kept as it is
        keep = [a for a in expr.args if _integer_division(a)]
        consts = [a for a in expr.args if a.is_number and not _integer_division(a)]
        others = [floatify(a) for a in expr.args if not a.is_number] + keep
        if consts:
            c = expr.func(*consts)
            if not (isinstance(expr, sp.Mul) and c == 1) and not (isinstance(expr, sp.Add) and c == 0):
                others.insert(0, _const(c))
        return expr.func(*others, evaluate=False)
    if isinstance(expr, sp.Pow):
        return sp.Pow(floatify(expr.base), expr.exp, evaluate=False)
    if expr.args:
        return expr.func(*[floatify(a) for a in expr.args])
    return expr


class _ExactFloats:
    """Printer mixin: floats printed to round-trip exactly, small powers as products."""

    def _print_Float(self, expr):  # noqa: N802 - SymPy printer protocol
        return repr(float(expr))

    def _print_Pow(self, expr, rational=False):  # noqa: N802
        if expr.exp == 1:
            return self.parenthesize(expr.base, 100)
        if expr.exp.is_Integer and 1 < expr.exp <= 4:
            b = self.parenthesize(expr.base, 100)
            return "(" + "*".join([b] * int(expr.exp)) + ")"
        if expr.exp.is_Integer and -4 <= expr.exp < 0:
            return "(1.0/" + self._print_Pow(sp.Pow(expr.base, -expr.exp, evaluate=False)) + ")"
        return super()._print_Pow(expr, rational=rational)


    def _print_Mul(self, expr):  # noqa: N802
        # poly · UnevaluatedExpr(d)^-1 is printed as one division: (poly)/(d)
        dens = [a for a in expr.args if isinstance(a, sp.Pow) and a.exp == -1
                and isinstance(a.base, sp.UnevaluatedExpr)]
        if len(dens) == 1:
            num = sp.Mul(*[a for a in expr.args if a is not dens[0]], evaluate=False)
            return f"({self._print(num)})/({self._print(dens[0].base.args[0])})"
        return super()._print_Mul(expr)


    _eft_prefix = ""
    _min = "min"
    _suffix = ""  # appended to the names in _renamed: the variables of one lane (see _lanes)
    _renamed: frozenset = frozenset()

    def renaming(self, suffix: str, names) -> "_ExactFloats":
        """A printer of the same kind that prints each symbol named in ``names`` with ``suffix``."""
        other = type(self)()
        other._suffix, other._renamed = suffix, frozenset(names)
        return other

    def _print_Symbol(self, expr):  # noqa: N802
        name = super()._print_Symbol(expr)
        return name + self._suffix if expr.name in self._renamed else name

    def _print_ClipAbove(self, expr):  # noqa: N802
        a, b = (self._print(x) for x in expr.args)
        return f"{self._min}({a}, {b})"

    def _print_ProductError(self, expr):  # noqa: N802
        a, b = (self._print(x) for x in expr.args)
        return f"{self._eft_prefix}_tp_lo({a}, {b})"

    def _print_SumError(self, expr):  # noqa: N802
        a, b = (self._print(x) for x in expr.args)
        return f"{self._eft_prefix}_ts_lo({a}, {b})"


class ScalarPrinter(_ExactFloats, PythonCodePrinter):
    """lambdify's ``math``-module printer (scalar code that numba compiles)."""


class ArrayPrinter(_ExactFloats, NumPyPrinter):
    """lambdify's NumPy printer: the same expression trees on arrays.  atan is the libm one
    applied elementwise (NumPy's SIMD arctan can differ from libm, which numba calls, by 1 ulp)."""

    _eft_prefix = "_np"
    _min = "numpy.minimum"

    def _print_atan(self, expr):  # noqa: N802
        return f"_libm_atan({self._print(expr.args[0])})"


def _common(names: tuple[str, ...]) -> list[tuple[str, sp.Expr]]:
    """Definitions of the helper variables the pieces use, in dependency order."""
    return [
        ("k2", k * k),
        ("w_in", (1 - k) * (1 + k)),
        ("w_out", (k - 1) * (k + 1)),
        ("S", sp.sqrt(sp.Symbol("w_out"))),
        (T.name, 2 * sp.atan(1 / (k + S))),
        # z = 1/k² from k clipped at Z_CLIP_K: k·k never overflows, and the computed series is
        # exactly 1 + 0 there either way (far_clip_holds), so the clip changes no result
        ("kz", ClipAbove(k, sp.Float(float(Z_CLIP_K)))),
        ("z", 1 / (sp.Symbol("kz") * sp.Symbol("kz"))),
        # k² = ph + pl and 1 − k² = wh + wl exactly (error-free transformations)
        ("ph", k * k),
        ("pl", ProductError(k, k)),
        ("wh", 1 - sp.Symbol("ph")),
        ("wl", sp.Add(SumError(1, -sp.Symbol("ph")), -sp.Symbol("pl"), evaluate=False)),
    ]


class ClipAbove(sp.Function):
    """min(a, b): printed as ``min`` (scalar code) or ``numpy.minimum`` (array code)."""


class ProductError(sp.Function):
    """a·b − fl(a·b), exact (Dekker): printed as a call of ``_tp_lo``."""


class SumError(sp.Function):
    """a + b − fl(a + b), exact (Knuth): printed as a call of ``_ts_lo``."""


def _compensated_poly_code(form: PolyForm) -> sp.Expr:
    """c · k^j · E(v) with the rounding of v and of the constant compensated:

        v = vh + vl exactly, E(v) = E(vh) + E'(vh) vl + O(vl²)   (|vl| ≤ 2⁻⁵³|v|, so the
        neglected term is below 2⁻¹⁰⁰ relative), and c·P = c_hi P + (err(c_hi·P) + c_lo P)
        with c = c_hi + c_lo to 106 bits; what is left is E's Horner rounding and the last one.
    """
    vh, vl = {"k2": (sp.Symbol("ph"), sp.Symbol("pl")), "w_in": (sp.Symbol("wh"), sp.Symbol("wl"))}[form.var]
    E = sum(c * x**i for i, c in enumerate(form.coeffs))
    Eh = sp.horner(E, wrt=x).subs(x, vh)
    dE = sp.horner(sp.diff(E, x), wrt=x).subs(x, vh) if sp.diff(E, x).free_symbols else sp.diff(E, x)
    P = sp.Add(sp.UnevaluatedExpr(Eh), sp.Mul(dE, vl), evaluate=False)
    if form.j:
        P = sp.Mul(k**form.j, sp.UnevaluatedExpr(P), evaluate=False)
    c_hi = sp.Float(float(sp.N(form.const, 40)), 17)
    c_lo = sp.Float(float(sp.N(form.const - sp.Rational(float(c_hi)), 40)), 17)
    Pu = sp.UnevaluatedExpr(P)
    return sp.Add(sp.Mul(c_hi, Pu, evaluate=False),
                  sp.UnevaluatedExpr(sp.Add(ProductError(c_hi, Pu), sp.Mul(c_lo, Pu, evaluate=False),
                                            evaluate=False)), evaluate=False)


class DoubleDouble(sp.Function):
    """Marker: evaluate the wrapped expression in double-double arithmetic (error-free
    transformations), so that its only rounding errors are libm atan's and the final one."""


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


def _dd_lines(exprs: list[sp.Expr], indent: str, array: bool = False, tag: str = "d",
              suffix: str = "", inputs: dict | None = None) -> tuple[list[str], list[str]]:
    """:func:`_dd_values` with the names of the hi parts of the results."""
    lines, values = _dd_values(exprs, indent, array, tag, suffix, inputs)
    return lines, [v.hi for v in values]


def _dd_values(exprs: list[sp.Expr], indent: str, array: bool = False, tag: str = "d",
               suffix: str = "", inputs: dict | None = None) -> tuple[list[str], list[_DD]]:
    """Code evaluating ``exprs`` (in k and the helpers S, θ*, w_out, k2) in double-double, sharing
    common subexpressions (S and θ* for F and M together); returns (lines, the results as
    :class:`_DD`).  Every name it reads or writes ends in ``suffix`` (one lane's copy).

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
    atan = "_libm_atan" if array else "math.atan"
    defs = dict(_common(()))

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
        elif e == T:
            # θ* = 2 atan(u), u = 1/(k + S) (half-angle; see theta_star_rewrite_holds): u in
            # double-double, hi from libm atan, lo from d(2 atan u)/du = 2/(1 + u²) times u's low part
            u = div(emit(sp.Integer(1)), add(emit(k), emit(S)))
            if u.lo is None:
                raise RewriteError("θ*: 1/(k + S) is not a double-double")
            name = new()
            lines.append(f"{indent}{name}h = 2.0*{atan}({u.hi})")
            lines.append(f"{indent}{name}l = 2.0*{u.lo}/(1.0 + {u.hi}*{u.hi})")
            v = _DD(f"{name}h", f"{name}l", normal=False)
        elif e == S:
            w = emit(sp.Symbol("w_out"))
            v = put(f"{pre}_dd_sqrt({full(w)})")
        elif isinstance(e, sp.Symbol) and e.name in defs:
            v = emit(defs[e.name])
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
            raise RewriteError(f"no double-double rule for {e!r}")
        memo[e] = v
        return v

    return lines, [emit(e) for e in exprs]


@dataclass(frozen=True)
class Block:
    """Code for some values: ``statements`` (lines, indented) computing the helper variables,
    then ``values`` (one printed expression per value), for a template to return or store."""

    statements: tuple[str, ...]
    values: tuple[str, ...]


def _block(exprs: list[sp.Expr], printer, indent: str, suffix: str = "") -> Block:
    """The statements computing the helper variables (and double-double parts) ``exprs`` need,
    and the printed values.  With ``suffix`` every variable of the block (k included) gets it, so
    that copies of the block for several inputs can be interleaved (:func:`_lanes`)."""
    defs = _common(())
    if suffix:
        printer = printer.renaming(suffix, {k.name, *(nm for nm, _ in defs)})
    dd_lines: list[str] = []
    dds = [e.args[0] for e in exprs if isinstance(e, DoubleDouble)]
    if dds:
        dd_lines, names = _dd_lines(dds, indent, array=isinstance(printer, ArrayPrinter), suffix=suffix)
        names = iter(names)
    exprs = [sp.Symbol(next(names)) if isinstance(e, DoubleDouble) else e for e in exprs]
    needed: set[str] = set()
    frontier = set().union(*[{str(v) for v in e.free_symbols} for e in exprs])
    while frontier:
        needed |= frontier
        new = set()
        for nm, d in defs:
            if nm in frontier:
                new |= {str(v) for v in d.free_symbols}
        frontier = new - needed
    lines = list(dd_lines)
    for nm, d in defs:
        if nm in needed:
            lines.append(f"{indent}{nm}{suffix} = {printer.doprint(floatify(d))}")
    values = [floatify(e) for e in exprs]
    if isinstance(printer, ArrayPrinter):  # whole-array code: each repeated subtree once
        shared, values = _shared_subtrees(values)
        lines += [f"{indent}{nm} = {printer.doprint(e)}" for nm, e in shared]
    return Block(tuple(lines), tuple(printer.doprint(e) for e in values))


def _shared_subtrees(exprs: list[sp.Expr]) -> tuple[list[tuple[str, sp.Expr]], list[sp.Expr]]:
    """Name each parenthesized subtree (``UnevaluatedExpr``) that occurs more than once, largest
    first: ([(name, subtree)], the expressions with the names).  The arithmetic is unchanged: a
    named subtree is replaced only where its parent has at most two operands (so the order of
    the parent's operations does not depend on how the printer sorts them) and is not a
    denominator (printed as one division)."""
    shared: list[tuple[str, sp.Expr]] = []
    while True:
        counts: dict[sp.Expr, int] = {}
        unsafe: set[sp.Expr] = set()
        for e in exprs:
            for node in sp.preorder_traversal(e):
                for a in node.args:
                    if isinstance(a, sp.UnevaluatedExpr):
                        counts[a] = counts.get(a, 0) + 1
                        if (isinstance(node, (sp.Add, sp.Mul)) and len(node.args) > 2) or isinstance(node, sp.Pow):
                            unsafe.add(a)
        reps = [a for a, c in counts.items() if c > 1 and a not in unsafe and not a.args[0].is_Atom]
        if not reps:
            return shared, exprs
        a = max(reps, key=sp.count_ops)
        name = sp.Symbol(f"c{len(shared)}")
        shared.append((name.name, a.args[0]))
        exprs = [_replaced(e, a, name) for e in exprs]


def _replaced(e: sp.Expr, old: sp.Expr, new: sp.Expr) -> sp.Expr:
    """``e`` with ``old`` replaced by ``new``, rebuilt without evaluation (no operand is
    reordered or merged, so the printed operations stay the same)."""
    if e == old:
        return new
    if not e.args:
        return e
    args = [_replaced(a, old, new) for a in e.args]
    if isinstance(e, (sp.Add, sp.Mul, sp.Pow)):
        return e.func(*args, evaluate=False)
    return e.func(*args)


def _bounds(pcs: tuple[Piece, ...]) -> list[float]:
    return [float(sp.N(p.hi, 30)) if p.hi != sp.oo else float("inf") for p in pcs]


def _piece_floats(hi: sp.Expr) -> str:
    return "math.inf" if hi == sp.oo else repr(float(sp.N(hi, 30)))


def _merged(names: tuple[str, ...]) -> list[tuple[sp.Expr, list[Piece]]]:
    """Common refinement of the pieces of several quantities: (hi, [piece of each])."""
    his = sorted({p.hi for nm in names for p in pieces(nm)}, key=lambda h: float(sp.N(h)) if h != sp.oo else 1e999)
    out = []
    for hi in his:
        chosen = []
        for nm in names:
            for p in pieces(nm):
                if (p.hi == sp.oo) or (hi != sp.oo and sp.N(hi) <= sp.N(p.hi)):
                    chosen.append(p)
                    break
        out.append((hi, chosen))
    return out


def _scalar_function(fname: str, names: tuple[str, ...], doc: str) -> list[str]:
    """Scalar function of one float k (see :func:`_piecewise_lines`)."""
    lines = [f"def {fname}(k):", f'    """{doc}"""']
    return lines + _piecewise_lines(names, "    ", lambda vals: f"return {', '.join(vals)}")


def _piecewise_lines(names: tuple[str, ...], ind: str, sink: Callable[[list[str]], str]) -> list[str]:
    """The pieces as scalar code.  The two common pieces (k ≤ 1 and the far series) are both
    evaluated and one is selected without a branch; the middle pieces follow in an if-chain
    (the rare case, so the one hard-to-predict branch is the first test).  ``sink(values)``
    gives the statement that delivers the values (``return …`` or stores into arrays)."""
    pr = ScalarPrinter()
    merged = _merged(names)
    (hi0, first), mids, (_, last) = merged[0], merged[1:-1], merged[-1]
    k_far = mids[-1][0]
    i2 = ind + "    "
    lines = [f"{ind}if k <= {_piece_floats(hi0)} or k > {_piece_floats(k_far)}:",
             f"{i2}# " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, first)),
             f"{i2}# " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, last))]
    body = _block([p.expr for p in first] + [p.expr for p in last], pr, i2)
    lines += body.statements
    vals = body.values
    nn = len(names)
    for j in range(nn):
        lines.append(f"{i2}a{j} = {vals[j]}")
        lines.append(f"{i2}b{j} = {vals[nn + j]}")
    lines.append(i2 + sink([f"a{j} if k <= {_piece_floats(hi0)} else b{j}" for j in range(nn)]))
    for i, (hi, chosen) in enumerate(mids):
        head = f"{ind}elif k <= {_piece_floats(hi)}:" if i < len(mids) - 1 else f"{ind}else:"
        lines.append(head)
        lines.append(f"{i2}# " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, chosen)))
        body = _block([p.expr for p in chosen], pr, i2)
        lines += body.statements
        lines.append(i2 + sink(list(body.values)))
    return lines


def _array_function(fname: str, names: tuple[str, ...], doc: str) -> list[str]:
    """The NumPy twin: the indices of the k of the two common pieces (k ≤ 1 and the last) and
    of the rest, which is then split among the middle pieces by comparisons on its own k; each
    piece's inputs are gathered by index and evaluated in blocks of NP_BLOCK (so that the
    temporaries of the long expressions stay in cache), and the values are scattered back.
    A piece sees only its own k (no overflow, no 0/0); a NaN goes to the last piece (NaN out)."""
    pr = ArrayPrinter()
    merged = _merged(names)
    (hi0, _), mids, k_far = merged[0], merged[1:-1], merged[-2][0]
    lo_s, far_s = _piece_floats(hi0), _piece_floats(k_far)
    count = " + ".join(f"(km > {_piece_floats(hi)}).view(numpy.int8)" for hi, _ in mids[:-1])
    pieces_ = ", ".join(f"_piece_{fname}_{i}" for i in range(len(merged)))
    lines = [f"def {fname}(k):", f'    """{doc}"""',
             "    outs = tuple(numpy.empty_like(k) for _ in range(%d))" % len(names),
             f"    mid = numpy.flatnonzero((k > {lo_s}) & (k <= {far_s}))",
             f"    fns = ({pieces_},)",
             f"    parts = [(numpy.flatnonzero(k <= {lo_s}), fns[0]), (numpy.flatnonzero(~(k <= {far_s})), fns[-1])]"]
    if len(mids) > 1:
        lines += ["    km = k[mid]",
                  f"    piece = {count}",
                  f"    parts += [(mid[piece == i], fns[1 + i]) for i in range({len(mids)})]"]
    else:
        lines += ["    parts.append((mid, fns[1]))"]
    lines += [
             "    for idx, fn in parts:",
             f"        for lo in range(0, idx.size, {NP_BLOCK}):",
             f"            j = idx[lo:lo + {NP_BLOCK}]",
             "            vals = fn(k[j])"]
    lines += [f"            outs[{j}][j] = vals[{j}]" for j in range(len(names))]
    lines.append("    return outs")
    for i, (hi, chosen) in enumerate(merged):
        lines.append("")
        lines.append("")
        lines.append(f"def _piece_{fname}_{i}(k):")
        body = _block([p.expr for p in chosen], pr, "    ")
        lines += body.statements
        lines.append(f"    return ({', '.join(body.values)},)")
    return lines


NP_BLOCK = 8192  # inputs per block of the NumPy twins (64 KiB per temporary)


def _loop(fname: str, names: tuple[str, ...] | None, nout: int, scalar: str = "") -> list[str]:
    """Loop kernel over a 1-D array; returns the number of inputs that are not ≥ 0 (NaN,
    negative), so the wrapper validates without another pass.

    Per block of BLOCK inputs: a branch-free loop (which the compiler vectorizes) evaluates the
    two common pieces (k ≤ 1 and the series for k > 2) for every k and selects one; a second
    loop lists, without a branch, the few k of each middle piece (1 < k ≤ 2, cut at k_c) in an
    index list of its own; each list is then evaluated by that piece alone, LANES inputs at a
    time.  Random k thus cost few mispredicted branches, and a k does only its own piece's work."""
    outs = ", ".join(f"out{j}" for j in range(nout))
    lines = ["@jit", f"def {fname}(karr, {outs}):",
             f'    """Fill {outs} from karr; return the number of karr[i] that are not >= 0."""',
             "    n = karr.shape[0]",
             "    bad = 0"]
    if names is None:
        lines += ["    for i in range(n):", "        k = karr[i]", "        bad += not k >= 0.0",
                  f"        out0[i] = {scalar}(k)", "    return bad"]
        return lines
    pr = ScalarPrinter()
    merged = _merged(names)
    (hi0, first), mids, (_, last) = merged[0], merged[1:-1], merged[-1]
    nn = len(names)
    # blocks of BLOCK inputs: the index buffers stay small and in cache
    lines += [f"    mid = numpy.empty(({len(mids)}, {BLOCK}), numpy.int64)",
              f"    for blo in range(0, n, {BLOCK}):",
              f"        bhi = min(n, blo + {BLOCK})",
              "        for i in range(blo, bhi):",
              "            k = karr[i]",
              "            bad += not k >= 0.0",
              "            # " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, first)),
              "            # " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, last))]
    body = _block([p.expr for p in first] + [p.expr for p in last], pr, "            ")
    lines += body.statements
    vals = body.values
    for j in range(nn):  # both values first, so that the choice is a select, not a branch
        lines.append(f"            a{j} = {vals[j]}")
        lines.append(f"            b{j} = {vals[nn + j]}")
    for j in range(nn):
        lines.append(f"            out{j}[i] = a{j} if k <= {_piece_floats(hi0)} else b{j}")
    lines += [f"        nmid{q} = 0" for q in range(len(mids))]
    lines += ["        for i in range(blo, bhi):  # apart from the loop above, which then vectorizes",
              "            k = karr[i]"]
    los = [hi0] + [hi for hi, _ in mids[:-1]]
    for q, ((hi, _), lo) in enumerate(zip(mids, los)):
        lines += [f"            mid[{q}, nmid{q}] = i",
                  f"            nmid{q} += (k > {_piece_floats(lo)}) & (k <= {_piece_floats(hi)})"]
    for q, (_, chosen) in enumerate(mids):
        lines += _lanes(q, chosen, names, pr, LANES)
        lines += [f"        for j in range(nmid{q} - nmid{q} % {LANES}, nmid{q}):",
                  f"            i = mid[{q}, j]",
                  "            k = karr[i]"]
        body = _block([p.expr for p in chosen], pr, "            ")
        lines += body.statements
        lines += [f"            out{j}[i] = {v}" for j, v in enumerate(body.values)]
    lines.append("    return bad")
    return lines


BLOCK = 512  # inputs per block of the loop kernels
LANES = 4  # inputs of one middle piece evaluated together, statement by statement interleaved


def _lanes(q: int, chosen: list[Piece], names: tuple[str, ...], pr, lanes: int) -> list[str]:
    """Middle piece ``q`` for ``lanes`` inputs of its index list at a time: the double-double
    chains are long and latency-bound, so independent lanes interleaved statement by statement
    run in parallel."""
    blocks = [_block([p.expr for p in chosen], pr, "", suffix=f"_{r}") for r in range(lanes)]
    ind = "            "
    out = [f"        for j in range(0, nmid{q} - nmid{q} % {lanes}, {lanes}):",
           ind + "# " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, chosen))]
    for r in range(lanes):
        out.append(f"{ind}i_{r} = mid[{q}, j + {r}]")
        out.append(f"{ind}k_{r} = karr[i_{r}]")
    for statements in zip(*(b.statements for b in blocks)):
        out += [ind + st for st in statements]
    for r, b in enumerate(blocks):
        out += [f"{ind}out{j}[i_{r}] = {v}" for j, v in enumerate(b.values)]
    return out


def npieces_of(names: tuple[str, ...]) -> int:
    return len(_merged(names)) - 2


# (public name, quantities, docstring)
FUNCTIONS = (
    ("force", ("force",), "F/(Nf), eq. (1.3)"),
    ("moment", ("moment",), "M/(Nf eps) about the contact centre, eq. (1.5)"),
    ("moment_about_ic", ("moment_about_ic",), "M_h/(Nf eps) about the instantaneous centre"),
    ("friction", ("force", "moment"), "(F/(Nf), M/(Nf eps)) sharing the common work"),
)


def _pade_lines() -> list[str]:
    """The fits in their printed form, one division, for k ≤ PADE_BIG; beyond it the leading
    term of the fit at infinity: its limit L when deg p = deg q (p/q would give ∞/∞ at k = ∞),
    L1/k when deg q = deg p + 1 (15πk in (1.6) overflows near the largest float, where the fit
    ≈ 1/(5k) is still a subnormal number); |fit − far form| ≤ 2⁻⁶⁰ |far form| there.  The array
    code evaluates each form at k clipped to its own range (then selects), so neither overflows
    nor divides by zero."""
    pr_s, pr_a = ScalarPrinter(), ArrayPrinter()
    kc, kf = sp.Symbol("kc"), sp.Symbol("kf")
    big = repr(float(PADE_BIG))
    lines = []
    for fname, expr, eq in (("force_pade", pade.force_pade(), "(1.4)"),
                            ("moment_pade", pade.moment_pade(), "(1.6)")):
        num, den = sp.fraction(sp.cancel(expr))
        drop = sp.degree(den, k) - sp.degree(num, k)
        if drop not in (0, 1):
            raise RewriteError(f"no far form for a fit with deg q - deg p = {drop}: {expr}")
        L, C = pade_far_bound(sp.cancel(expr * k**drop))  # |k^drop fit − L| ≤ C/k for k ≥ 1
        if L == 0 or not C / PADE_BIG < sp.Rational(1, 2**60) * abs(L):
            raise RewriteError("PADE_BIG too small")
        near = floatify(expr)
        if drop:
            far = floatify(L / k)
            far_s, far_a = pr_s.doprint(far), pr_a.doprint(far.subs(k, kf))
            note = f"; for k > 2**1000 ({L})/k (|k fit - {L}| <= {C}/k)"
        else:
            far_s = far_a = repr(float(L))
            note = f"; for k > 2**1000 the limit {L} (|fit - L| <= {C}/k)"
        body_s = f"{pr_s.doprint(near)} if k <= {big} else {far_s}"
        body_a = f"numpy.where(k <= {big}, {pr_a.doprint(near.subs(k, kc))}, {far_a})"
        lines += ["", "", "@jit", f"def {fname}_scalar(k):", f'    """Eq. {eq}: {expr}{note}."""',
                  f"    return {body_s}", "", "",
                  f"def {fname}_array(k):", f'    """Eq. {eq}: {expr}, NumPy."""',
                  f"    kc = numpy.minimum(k, {big})"]
        if drop:
            lines.append(f"    kf = numpy.maximum(k, {big})")
        lines += [f"    return ({body_a},)"]
        lines += [""] * 2 + _loop(f"{fname}_loop", None, 1, f"{fname}_scalar")
    return lines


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
    of another derivation printed as in :func:`_dd_lines`."""
    lines, values = _dd_values(exprs, indent, array=True, tag="u", inputs=inputs)
    return lines, [(v.hi, v.lo if v.lo is not None else "0.0") for v in values]


def numpy_dd_import() -> str:
    """The import of the NumPy double-double helpers (``_np_dd_*``, ``_np_two_prod``, …) from
    ``numeric/_generated.py``, which prints them once, for another generated module."""
    plain = _DD_TEMPLATE.substitute(title="", jit="", p="_np", product_error="dekker_product_error")
    names = re.findall(r"^def (\w+)\(", plain, flags=re.M)
    return f"from ._generated import {', '.join(names)}"


def _dd_helpers() -> str:
    """The double-double helpers twice: compiled (``_dd_*``, the product error by one fused
    multiply-add) and plain NumPy (``_np_dd_*``, Dekker's splitting: the same exact value)."""
    compiled = _DD_TEMPLATE.substitute(title="double-double arithmetic (Dekker, Knuth)", jit="@jit\n", p="",
                                       product_error="product_error")
    plain = _DD_TEMPLATE.substitute(title="the same, for the NumPy path; double-double arithmetic (Dekker, Knuth)",
                                    jit="", p="_np", product_error="dekker_product_error")
    return compiled + "\n\n" + plain


HEADER = '''"""Generated by ``contensou-sym regenerate`` from contensou_sym.emit; DO NOT EDIT.

Each function evaluates a piece-wise stable rewrite of a derived closed form (stable_forms.py
holds the rewrites, their symbolic checks and the series error bounds; emit.py prints them).
``*_scalar`` take one float (compiled by numba when available), ``*_loop`` fill output arrays
from a 1-D input, ``*_array`` are the pure-NumPy twins (same expression trees, printed by
SymPy's NumPy printer).
"""
# fmt: off
# ruff: noqa
import math

import numpy

from ._kernels import dekker_product_error, jit, product_error


def _libm_atan(x):
    """math.atan elementwise, so that the NumPy path gives the compiled path's numbers
    (NumPy's SIMD arctan can differ from libm, which numba calls, by 1 ulp)."""
    return numpy.fromiter(map(math.atan, x.tolist()), numpy.float64, x.size)


'''


def build_friction_module() -> str:
    """Text of ``numeric/_generated.py``."""
    lines = [HEADER, _dd_helpers()]
    for nm in ("force", "moment", "moment_about_ic"):
        bounds = ", ".join(_piece_floats(p.hi) for p in pieces(nm)[:-1])
        lines.append(f"_BOUNDS_{nm.upper()} = numpy.array([{bounds}])")
    names_fm = ("force", "moment")
    bounds = ", ".join(_piece_floats(h) for h, _ in _merged(names_fm)[:-1])
    lines.append(f"_BOUNDS_FORCE_MOMENT = numpy.array([{bounds}])")
    for fname, names, doc in FUNCTIONS:
        lines += ["", ""]
        lines += ["@jit"] + _scalar_function(f"{fname}_scalar", names, doc)
        lines += ["", ""] + _loop(f"{fname}_loop", names, len(names))
        lines += ["", ""] + _array_function(f"{fname}_array", names, doc + " (NumPy)")
    lines += _pade_lines()
    return "\n".join(lines) + "\n"

