"""The notation page: every symbol of :mod:`contensou_sym.symbols`, its meaning and its equation.

Read from the symbol table's own source, so that the page cannot drift from it: the meaning of a
symbol is the comment on the line that creates it, else its row in the module's docstring table;
its place in the paper is the first equation number, e.g. ``(2.2)``, in that meaning, else the
part of the paper named by the comment heading its block (``# --- section 2: …``).
"""

from __future__ import annotations

import ast
import re
from importlib import resources

import sympy as sp

__all__ = ["symbols", "PROOFS"]

_EQUATION = re.compile(r"\(\d\.\d\)")

#: The symbols whose line in the table has no comment of its own.
_UNCOMMENTED = {"N": "normal load", "f": "coefficient of dry friction",
                "omega_x": "angular velocity of the sphere, component along x, (2.1)",
                "omega_y": "angular velocity of the sphere, component along y, (2.1)",
                "omega_z": "angular velocity of the sphere about the vertical (the spin), (2.4)"}


#: The letters of the proofs (step 11, :mod:`contensou_sym.proofs`), which are local to them and
#: not in the symbol table: (the letter in SymPy's syntax, its meaning, where).
PROOFS = (
    ("e", "the error of a law: $R/X - 1$ (relative) or $R - X$ (absolute), $R$ the law, $X$ the exact law (1.3) or (1.5)",
     "step 11"),
    ("[lo, hi]", "an enclosure: $lo <= max(abs(e)) <= hi$, proved by ball arithmetic", "step 11"),
    ("y", "the variable of the middle piece $1 <= k <= 13/5$: $y = sqrt(1 - 1/k**2)$", "step 11"),
    ("u", "the variable of the far piece $13/5 <= k <= oo$: $u = 1/k$ (not the speed $u$ of section 2)", "step 11"),
    ("m, r", "the midpoint and half-width of a subinterval of a piece, in its Taylor bound", "step 11"),
)


def _docstring_meanings(doc: str) -> dict[str, str]:
    """The rows of the docstring's table: ``name(s)`` → meaning (continuation lines joined)."""
    out, last = {}, None
    for line in doc.splitlines():
        if not line.strip() or line.startswith("==="):
            continue
        m = re.match(r"(\S+(?:, \S+)*)\s{2,}(.*)", line)
        if m and not line.startswith(" "):
            last = [n.strip() for n in m.group(1).split(",")]
            for n in last:
                out[n] = m.group(2).strip()
        elif last and line.startswith(" "):
            for n in last:
                out[n] += " " + line.strip()
    return out


def symbols() -> list[tuple[sp.Symbol, str, str]]:
    """(symbol, meaning, equation or section) for every symbol, in the order of the table.

    >>> sym, meaning, where = symbols()[0]
    >>> sym, meaning[:31], where
    (k, 'h/ε = v/(ε|ω|): distance of the', 'section 1')
    """
    from ..derive import symbols as table

    path = resources.files("contensou_sym") / "derive" / "symbols.py"
    source = path.read_text(encoding="utf-8")
    tree = ast.parse(source)
    doc = _docstring_meanings(ast.get_docstring(tree) or "")
    lines = source.splitlines()
    out, part = [], "section 1"
    heads = {i + 1: ln for i, ln in enumerate(lines) if ln.startswith("# ---")}
    for node in tree.body:
        for head_line in [n for n in heads if n < node.lineno]:
            m = re.match(r"# -+ (.*?)(?::| -|$)", heads.pop(head_line))
            part = m.group(1).strip() if m else part
        if not isinstance(node, ast.Assign):
            continue
        targets = node.targets[0]
        names = [t.id for t in (targets.elts if isinstance(targets, ast.Tuple) else [targets])]
        comment = lines[node.end_lineno - 1].partition("#")[2].strip()
        for name in names:
            sym = getattr(table, name, None)
            if not isinstance(sym, sp.Symbol):
                continue
            meaning = comment or doc.get(name) or doc.get(sym.name, "")
            meaning = meaning or _UNCOMMENTED.get(name, "")
            eq = _EQUATION.search(meaning)
            out.append((sym, meaning, eq.group(0) if eq else part))
    return out
