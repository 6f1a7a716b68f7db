"""What the derivation scripts show: formulas, tables, verdicts and figures.

The scripts in :mod:`contensou_sym.derivations` are the teaching reference.  They never print
TeX: they hand SymPy expressions (and plain text) to :func:`show`, :func:`table`,
:func:`verdicts` and :func:`figure`.  Run as a script (or in a notebook), these print plain text
(``str`` of the expression, which SymPy writes as Python syntax); run by ``contensou-sym report``
(:mod:`contensou_sym.report`), they are recorded instead and rendered as MathML, HTML tables and
embedded SVG figures.

One item of the record is a tuple ``(kind, payload)``:

* ``("line", parts)``           text (``str``, in which ``$...$`` is a formula in SymPy's syntax),
  measured numbers (float, mpf: shown to 4 significant digits, or :func:`number` for another
  count) and math (anything else SymPy can sympify);
* ``("table", (header, rows))`` cells as in ``line``;
* ``("verdicts", patterns)``    the errata and the checks of ``contensou-sym verify`` whose
  equation or name matches one of the glob ``patterns`` (a script run alone prints where to
  find them);
* ``("figure", name)``          a figure of :mod:`contensou_sym.plots` by its function's name;
* ``("code", text)``            verbatim text (a listing of generated code, say).
"""

from __future__ import annotations

import fnmatch
from typing import Any, Iterable, Sequence
from ..base.args import choice

__all__ = ["show", "table", "verdicts", "figure", "code", "recording", "matches", "number"]

_RECORD: list[tuple[str, Any]] | None = None


class recording:
    """Context manager: while active, what the functions of this module are given is appended
    to the list it returns instead of being printed.

    >>> import sympy as sp
    >>> with recording() as items:
    ...     show("F(1) =", 9 * sp.pi / 32)
    >>> items
    [('line', ('F(1) =', 9*pi/32))]
    """

    def __enter__(self) -> list[tuple[str, Any]]:
        global _RECORD
        self._saved, _RECORD = _RECORD, []
        return _RECORD

    def __exit__(self, *exc) -> None:
        global _RECORD
        _RECORD = self._saved


def _emit(kind: str, payload: Any, text: str) -> None:
    if _RECORD is None:
        print(text)
    else:
        _RECORD.append((kind, payload))


def _plain(part: Any) -> str:
    """The text of a part: prose without its ``$`` marks, numbers to 4 digits, the rest ``str``."""
    from ..verification.verdicts import Number, plain

    if isinstance(part, str):
        return plain(part)
    if isinstance(part, float) or type(part).__name__ == "mpf":
        return str(Number(part, 4))
    return str(part)


def number(value, digits: int = 4):
    """A measured number to show with ``digits`` significant digits (m × 10ⁿ in a report).

    >>> number(0.000123456)
    Number(value=0.000123456, digits=4)
    """
    from ..verification.verdicts import Number

    return Number(value, digits)


def show(*parts: Any) -> None:
    """One line of text and formulas: ``show("F(1) =", expr)``; strings are text, the rest math.

    >>> import sympy as sp
    >>> show("F(1) =", 9 * sp.pi / 32)
    F(1) = 9*pi/32
    """
    _emit("line", parts, " ".join(_plain(p) for p in parts))


def table(header: Sequence[str], rows: Iterable[Sequence[Any]]) -> None:
    """A table; each cell is text (``str``) or math.

    >>> table(("k", "F"), [(0, 0), (1, "9π/32")])
    k | F
    0 | 0
    1 | 9π/32
    >>> table(("k", "F"), [(0,)])
    Traceback (most recent call last):
        ...
    ValueError: rows must have 2 cells (the header's length)
    """
    rows = [tuple(r) for r in rows]
    if any(len(r) != len(header) for r in rows):
        raise ValueError(f"rows must have {len(header)} cells (the header's length)")
    text = "\n".join(" | ".join(_plain(c) for c in r) for r in [tuple(header), *rows])
    _emit("table", (tuple(header), rows), text)


def matches(patterns: Sequence[str], *fields: str) -> bool:
    """True when one of the glob ``patterns`` matches one of ``fields`` (a pattern without a
    wildcard matches as a substring).

    >>> matches(["(1.3)"], "(1.3) k <= 1"), matches(["tau*"], "(2.6)", "tau* exact"), matches(["(1.5)"], "(1.3)")
    (True, True, False)
    """
    for p in patterns:
        glob = p if any(ch in p for ch in "*?[") else f"*{p}*"
        if any(fnmatch.fnmatchcase(f, glob) for f in fields):
            return True
    return False


def verdicts(*patterns: str) -> None:
    """The paper's printed formulas against the derived ones, and the checks, for the equations
    matching ``patterns`` (globs on the equation or the check's name: ``"(1.3)"``, ``"tau*"``).

    In a report this is a table of printed formula, derived formula, status, note, and the
    records of ``contensou-sym verify`` that prove it.  Run as a script it says where they are
    (computing every erratum of the paper takes a minute; the report and ``verify`` do it once).

    >>> verdicts("(1.3)", "(1.5)")
    [verdicts on (1.3), (1.5): contensou-sym report, or contensou-sym verify --only PATTERN]
    """
    if not patterns:
        raise ValueError("patterns: give at least one equation or check-name pattern")
    _emit("verdicts", patterns, f"[verdicts on {', '.join(patterns)}: contensou-sym report, "
                                f"or contensou-sym verify --only PATTERN]")


def figure(name: str) -> None:
    """The figure drawn by :mod:`contensou_sym.plots`'s function ``name`` (in a report; run as a
    script this says how to draw it).

    >>> figure("fig2_friction_law")
    [figure fig2_friction_law: contensou-sym plot --only fig2_friction_law]
    >>> figure("fig1")
    Traceback (most recent call last):
        ...
    ValueError: name must be one of 'fig2_friction_law', ..., got 'fig1'
    """
    from . import plots

    choice("name", name, sorted(plots.FIGURES))
    _emit("figure", name, f"[figure {name}: contensou-sym plot --only {name}]")


def code(text: str) -> None:
    """Verbatim text (a code listing).

    >>> code("def force(k): ...")
    def force(k): ...
    """
    _emit("code", str(text), str(text))
