"""SymPy expressions as presentation MathML (MathML Core: rendered natively by Chromium and
Firefox, so the report needs no script and no network).

SymPy's presentation printer, with the notation of the paper where its default is a function
name: a brace and a two-column table for ``Piecewise``, ₚF_q(a; b; z) for ``hyper``, the
Pochhammer symbol (a)ⱼ for ``RisingFactorial``, O(·) for ``Order``, and the package's symbol
names (``theta_star`` → θ*, ``kappa2`` → κ², ``m_ell`` → m).
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.mathml import MathMLPresentationPrinter

__all__ = ["to_mathml"]

_NAMES = {"theta_star": ("θ", "*"), "kappa2": ("κ", "2"), "m_ell": ("m", None)}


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
        return super()._print_Symbol(sym, style)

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
    return f'<math xmlns="http://www.w3.org/1998/Math/MathML"{mode}>{body}</math>'
