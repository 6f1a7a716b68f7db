"""SymPy expressions as presentation MathML (MathML Core: rendered natively by Chromium and
Firefox, so the report needs no script and no network).

SymPy's presentation printer, with the notation of the paper where its default is a function
name: a brace and a two-column table for ``Piecewise``, ₚF_q(a; b; z) for ``hyper``, the
Pochhammer symbol (a)ⱼ for ``RisingFactorial``, O(·) for ``Order``, and the package's symbol
names (``theta_star`` → θ*, ``kappa2`` → κ², ``m_ell`` → m).
"""

from __future__ import annotations

import re

import sympy as sp
from sympy.printing.mathml import MathMLPresentationPrinter

__all__ = ["to_mathml", "formula", "number", "LOCALS"]

_NAMES = {"theta_star": ("θ", "*"), "tau_star": ("τ", "*"), "kappa2": ("κ", "2"), "m_ell": ("m", None),
          "mu2": ("μ", "2"), "x_h": ("x", None), "k_star": ("k", "*")}


def _locals() -> dict:
    """The names a formula in text may use: every symbol of :mod:`contensou_sym.symbols` by its
    Python name and by its own, and plain symbols for the letters SymPy would take for its
    functions and constants (N, S, E, Q, O, gamma, beta, zeta, lambda)."""
    from ..derive import symbols as s

    out = {name: sp.Symbol(name) for name in ("N", "S", "E", "Q", "O", "I", "gamma", "beta", "zeta", "tau_star", "e")}
    for name, obj in vars(s).items():
        if isinstance(obj, sp.Symbol):
            out.setdefault(obj.name, obj)
            out[name] = obj
    out["eps"] = s.eps
    out["lam"] = s.lam
    return out


LOCALS = _locals()


class _Printer(MathMLPresentationPrinter):
    def _el(self, tag: str, *children, text: str | None = None):
        e = self.dom.createElement(tag)
        if text is not None:
            e.appendChild(self.dom.createTextNode(text))
        for c in children:
            e.appendChild(c)
        return e

    def _fenced(self, inner, left: str = "(", right: str = ")"):
        return self._el("mrow", self._el("mo", text=left), inner, self._el("mo", text=right))

    def _print_Symbol(self, sym, style="plain"):
        if sym.name in _NAMES:
            base, sup = _NAMES[sym.name]
            mi = self._el("mi", text=base)
            return mi if sup is None else self._el("msup", mi, self._el("mi" if sup == "*" else "mn", text=sup))
        m = re.fullmatch(r"([A-Za-z]+?)(d?dot)", sym.name)
        if m:  # xdot, yddot: Newton's dots over the letter
            over = self._el("mover", self._print_Symbol(sp.Symbol(m.group(1)), style),
                            self._el("mo", text="\u02d9" if m.group(2) == "dot" else "\u00a8"))
            over.setAttribute("accent", "true")
            return over
        return super()._print_Symbol(sym, style)

    def _print_Function(self, expr):
        from sympy.core.function import AppliedUndef

        if not isinstance(expr, AppliedUndef):
            return super()._print_Function(expr)
        args = self._el("mrow")
        for j, a in enumerate(expr.args):
            if j:
                args.appendChild(self._el("mo", text=","))
            args.appendChild(self._print(a))
        return self._el("mrow", self._print_Symbol(sp.Symbol(expr.func.__name__)), self._fenced(args))

    def _print_Piecewise(self, expr):
        rows = self._el("mtable", *(
            self._el("mtr", self._el("mtd", self._print(e)),
                     self._el("mtd", self._el("mtext", text="otherwise") if c is sp.true else
                              self._el("mrow", self._el("mtext", text="if\u2009"), self._print(c))))
            for e, c in expr.args))
        rows.setAttribute("columnalign", "left")
        return self._el("mrow", self._el("mo", text="{"), rows)

    def _print_hyper(self, expr):
        name = self._el("mmultiscripts", self._el("mi", text="F"),
                        self._el("mn", text=str(len(expr.bq))), self._el("none"),
                        self._el("mprescripts"), self._el("mn", text=str(len(expr.ap))), self._el("none"))
        args = self._el("mrow")
        for i, part in enumerate((expr.ap, expr.bq, (expr.argument,))):
            if i:
                args.appendChild(self._el("mo", text=";"))
            for j, a in enumerate(part):
                if j:
                    args.appendChild(self._el("mo", text=","))
                args.appendChild(self._print(a))
        return self._el("mrow", name, self._fenced(args))

    def _print_RisingFactorial(self, expr):
        a, n = expr.args
        return self._el("msub", self._fenced(self._print(a)), self._print(n))

    def _print_Order(self, expr):
        return self._el("mrow", self._el("mi", text="O"), self._fenced(self._print(expr.expr)))

    def _print_Float(self, expr):
        from mpmath.libmp import prec_to_dps

        return _number_node(self, expr, min(15, prec_to_dps(expr._prec)))

    def _print_BooleanTrue(self, expr):
        return self._el("mi", text="true")

    def _print_BooleanFalse(self, expr):
        return self._el("mi", text="false")


def to_mathml(expr, display: bool = False) -> str:
    """The ``<math>`` element of ``expr`` (anything :func:`sympy.sympify` takes; lists and
    tuples print as tuples); ``display`` gives a block formula.

    >>> to_mathml(sp.Symbol("theta_star"))
    '<math xmlns="http://www.w3.org/1998/Math/MathML"><msup><mi>&#952;</mi><mi>*</mi></msup></math>'
    >>> k = sp.Symbol("k", positive=True)
    >>> to_mathml(k**2 / 2, display=True)
    '<math xmlns="http://www.w3.org/1998/Math/MathML" display="block"><mrow><mfrac><msup><mi>k</mi><mn>2</mn></msup><mn>2</mn></mfrac></mrow></math>'
    """
    if isinstance(expr, (list, tuple)):
        expr = sp.Tuple(*expr)
    body = _Printer().doprint(sp.sympify(expr))
    mode = ' display="block"' if display else ""
    return f'<math xmlns="http://www.w3.org/1998/Math/MathML"{mode}>{_minus(body)}</math>'


_RELATIONS = ("<=", ">=", "->", "==", "=", "<", ">", "~", "≈", "≤", "≥", "→")
_SHOWN = {"<=": "≤", ">=": "≥", "->": "→", "==": "=", "~": "∼", "<": "&lt;", ">": "&gt;"}  # the printer writes text unescaped


def _split_relations(src: str) -> list[str]:
    """``a = b <= c`` as ``[a, "=", b, "<=", c]``: relations outside brackets only."""
    out, depth, start, i = [], 0, 0, 0
    while i < len(src):
        ch = src[i]
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif depth == 0:
            rel = next((r for r in _RELATIONS if src.startswith(r, i)), None)
            if rel and not (rel in "<>" and src.startswith(rel * 2, i)):
                out += [src[start:i].strip(), rel]
                i += len(rel)
                start = i
                continue
        i += 1
    return out + [src[start:].strip()]


def formula(src: str, display: bool = False) -> str:
    """The ``<math>`` of a formula written in SymPy's syntax, as typed (not simplified: parsed
    with ``evaluate=False``), with the package's symbol names (:data:`LOCALS`) and a chain of
    relations (=, <=, >=, <, >, ~, ->) between terms; an empty term (``F(1) =`` …) is skipped.

    >>> formula("F(1) = 9*pi/32")   # doctest: +ELLIPSIS
    '<math ...><mrow><mrow><mi>F</mi>...<mo>=</mo><mrow><mfrac>...<mi>&pi;</mi></mrow><mn>32</mn></mfrac></mrow></mrow></math>'
    """
    from sympy.parsing.sympy_parser import parse_expr

    printer = _Printer({"order": "none"})
    row = printer.dom.createElement("mrow")
    for j, piece in enumerate(_split_relations(src)):
        if j % 2:
            row.appendChild(printer._el("mo", text=_SHOWN.get(piece, piece)))
        elif piece:
            names = dict(LOCALS)
            piece = re.sub(r"\b([A-Za-z]\w*)('+)", lambda m: m.group(1) + "__prime" * len(m.group(2)), piece)
            for called in re.findall(r"\b([A-Za-z_]\w*)\(", piece):  # sigma(rho): a function, not the symbol
                base, primes = called.split("__prime")[0], called.count("__prime")
                if called in names or primes:
                    name = names[base].name if base in names else base
                    names[called] = sp.Function(name + "′" * primes)
            row.appendChild(_node(printer, parse_expr(piece, local_dict=names, evaluate=False)))
    mode = ' display="block"' if display else ""
    return f'<math xmlns="http://www.w3.org/1998/Math/MathML"{mode}>{_minus(row.toxml())}</math>'


def _node(printer, value):
    """The MathML node of a parsed term; a list ``[a, b]`` (an interval as written) in brackets, a
    tuple in parentheses."""
    if not isinstance(value, (list, tuple)):
        return printer._print(value)
    left, right = "[]" if isinstance(value, list) else "()"
    row = printer._el("mrow", printer._el("mo", text=left))
    for j, item in enumerate(value):
        if j:
            row.appendChild(printer._el("mo", text=","))
        row.appendChild(_node(printer, item))
    row.appendChild(printer._el("mo", text=right))
    return row


def _minus(markup: str) -> str:
    """The minus sign U+2212 where SymPy's printer writes a hyphen."""
    return markup.replace("<mo>-</mo>", "<mo>\u2212</mo>")


def _number_node(printer, value, digits: int):
    """m × 10ⁿ as MathML nodes, ``digits`` significant digits (fixed notation from 10⁻³ to 10⁵)."""
    import mpmath

    text = mpmath.nstr(mpmath.mpf(value), digits, min_fixed=-3, max_fixed=5) if mpmath.isfinite(value) else (
        "∞" if value > 0 else "−∞")
    mant, _, exp = text.partition("e")
    neg = mant.startswith("-")
    mant = mant.lstrip("-")
    if "." in mant and not exp:
        mant = mant.rstrip("0").rstrip(".") if mant.endswith("0") and "." in mant else mant
    node = printer._el("mn", text=mant)
    if exp:
        power = printer._el("msup", printer._el("mn", text="10"),
                            printer._el("mn", text=str(int(exp))) if int(exp) >= 0 else
                            printer._el("mrow", printer._el("mo", text="−"), printer._el("mn", text=str(-int(exp)))))
        node = node if mant != "1.0" and mant != "1" else None
        node = printer._el("mrow", node, printer._el("mo", text="×"), power) if node is not None else power
    return printer._el("mrow", printer._el("mo", text="−"), node) if neg else node


def number(value, digits: int = 3) -> str:
    """The ``<math>`` of a measured number with ``digits`` significant digits, as m × 10ⁿ.

    >>> number(1.2345e-7)           # doctest: +ELLIPSIS
    '<math ...><mrow><mn>1.23</mn><mo>×</mo><msup><mn>10</mn><mrow><mo>−</mo><mn>7</mn></mrow></msup></mrow></math>'
    >>> number(0.5)                 # doctest: +ELLIPSIS
    '<math ...><mn>0.5</mn></math>'
    """
    node = _number_node(_Printer(), value, digits)
    return f'<math xmlns="http://www.w3.org/1998/Math/MathML">{node.toxml()}</math>'
