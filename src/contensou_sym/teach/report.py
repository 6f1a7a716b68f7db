"""``contensou-sym report``: the worked solution of the paper as a static HTML site.

The derivation scripts shipped in :mod:`contensou_sym.derivations` (percent-cell format, one per
step of the paper) are run cell by cell in one interpreter.  What a cell hands to
:mod:`contensou_sym.display` is recorded and rendered: formulas as presentation MathML
(:mod:`contensou_sym.mathml`), tables, the verdict tables (the printed formula of
:mod:`contensou_sym.paper` beside the derived one, the computed status and note, and the records
of ``contensou-sym verify`` that prove it) and the figures of :mod:`contensou_sym.plots` as SVG.
Markdown cells become prose; code cells are shown as they are.

The site is ``index.html`` (the steps, what each covers, the counts of verdicts), one page per
step, ``errata.html`` (every printed formula or claim that the derivation corrects or had to
reconstruct) and ``figures/``.  It needs no network and no script to view, and two builds of the
same source write the same bytes (no time stamps; figures with a fixed hash salt).
"""

from __future__ import annotations

import contextlib
import html
import io
import re
import sys
import time
import traceback
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Iterable, Sequence

from . import display
from ..verification.verdicts import STATUSES

__all__ = ["scripts", "cells", "Step", "run_step", "build", "run"]

PAPER = "V. Ph. Zhuravlev, “The model of dry friction in the problem of the rolling of rigid bodies”, 1999"


def scripts() -> list[Path]:
    """The derivation scripts shipped with the package, in the order of the paper.

    >>> [p.name for p in scripts()][:2]
    ['01_hertz_contact.py', '02_q_integrals.py']
    """
    folder = Path(str(resources.files("contensou_sym") / "teach" / "derivations"))
    return sorted(folder.glob("[0-9][0-9]_*.py"))


def cells(source: str) -> list[tuple[str, str]]:
    r"""The percent-format cells of a script: ``("markdown", text)`` (comment marks removed) or
    ``("code", source)``, in order; empty cells are dropped.

    >>> cells("# %% [markdown]\n# # A title\n# %%\nx = 1\nshow(x)\n")
    [('markdown', '# A title'), ('code', 'x = 1\nshow(x)')]
    """
    out: list[tuple[str, list[str]]] = []
    for line in source.splitlines():
        if line.startswith("# %%"):
            out.append(("markdown" if "[markdown]" in line else "code", []))
        elif out:
            out[-1][1].append(line)
        elif line.strip():
            out.append(("code", [line]))
    result = []
    for kind, lines in out:
        if kind == "markdown":
            lines = [ln[2:] if ln.startswith("# ") else ln.lstrip("#") for ln in lines]
        text = "\n".join(lines).strip("\n")
        if text.strip():
            result.append((kind, text))
    return result


@dataclass
class Step:
    r"""One script run: its title, its cells with what each recorded, and whether it failed.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     script = Path(folder) / "01_demo.py"
    ...     _ = script.write_text("# %% [markdown]\n# # 1. A demo\n# %%\nprint(6 * 7)\n", encoding="utf-8")
    ...     step = run_step(script)
    >>> step.name, step.title, step.error, step.cells[1][2]
    ('01_demo', '1. A demo', '', [('code', '42\n')])
    """

    name: str
    title: str
    cells: list[tuple[str, str, list]] = field(default_factory=list)  # (kind, text, recorded items)
    error: str = ""
    seconds: float = 0.0


def run_step(path: Path) -> Step:
    r"""Run the cells of one script in a fresh namespace, recording what each shows.

    >>> import tempfile
    >>> source = ("# %%\nimport sympy as sp\nfrom contensou_sym.teach.display import show\n"
    ...           "show('F(1) =', 9 * sp.pi / 32)\n")
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     script = Path(folder) / "01_demo.py"
    ...     _ = script.write_text(source, encoding="utf-8")
    ...     step = run_step(script)
    >>> step.cells[0][2]                        # what the cell showed, recorded
    [('line', ('F(1) =', 9*pi/32))]
    """
    source = path.read_text(encoding="utf-8")
    parts = cells(source)
    title = next((t.splitlines()[0].lstrip("# ").strip() for k, t in parts if k == "markdown"), path.stem)
    step = Step(path.stem, title)
    namespace: dict[str, Any] = {"__name__": "__main__", "__file__": str(path)}
    t0 = time.perf_counter()
    for kind, text in parts:
        if kind == "markdown":
            step.cells.append((kind, text, []))
            continue
        buf = io.StringIO()
        with display.recording() as items, contextlib.redirect_stdout(buf):
            try:
                exec(compile(text, str(path), "exec"), namespace)  # noqa: S102 - our own shipped scripts
            except Exception:  # noqa: BLE001 - the page shows the traceback; build() exits 1
                step.error = traceback.format_exc(limit=-3)
        if buf.getvalue():
            items.append(("code", buf.getvalue()))
        step.cells.append((kind, text, list(items)))
        if step.error:
            break
    step.seconds = time.perf_counter() - t0
    return step


# --- rendering -------------------------------------------------------------------------------

FONT = "STIXMath-Regular.otf"  # STIX fonts 1.1.1, SIL Open Font License 1.1 (fonts/OFL.txt)

_CSS = """
@font-face{font-family:"STIX Math";src:url(fonts/STIXMath-Regular.otf) format("opentype");font-display:block}
body{font:16px/1.5 system-ui,sans-serif;max-width:62rem;margin:0 auto;padding:0 1rem 4rem;color:#1d1d1f}
nav{font-size:.9rem;padding:.6rem 0;border-bottom:1px solid #ddd;margin-bottom:1rem}
nav a{margin-right:.8rem}
h1{font-size:1.6rem}h2{font-size:1.25rem;margin-top:2rem}h3{font-size:1.05rem}
pre{background:#f6f8fa;padding:.6rem .8rem;overflow-x:auto;font-size:.82rem;line-height:1.35;white-space:pre}
pre.code{border-left:3px solid #9ab;margin:.2rem 0}
details.code{margin:.4rem 0}details.code>summary{cursor:pointer;font-size:.8rem;color:#57606a}
p.out{margin:.3rem 0 .3rem 1rem}
main p,main li{overflow-x:auto;overflow-y:hidden}
math{font-family:"STIX Math",math;font-size:1.12em;math-style:normal}
.scroll,td>.cell{overflow-x:auto;overflow-y:hidden;max-width:100%;padding:.15em 0;
 background:linear-gradient(to right,#fff 30%,rgba(255,255,255,0)) left/2.5em 100% no-repeat local,
 linear-gradient(to left,#fff 30%,rgba(255,255,255,0)) right/2.5em 100% no-repeat local,
 radial-gradient(farthest-side at 0 50%,rgba(0,0,0,.25),transparent) left/.9em 100% no-repeat scroll,
 radial-gradient(farthest-side at 100% 50%,rgba(0,0,0,.25),transparent) right/.9em 100% no-repeat scroll}
.lead{font-size:1.03rem;border-bottom:1px solid #eee;padding-bottom:.6rem}
.found{background:#f6f8fa;border-left:3px solid #1a7f37;padding:.4rem .8rem;font-size:.92rem}
p.see{font-size:.88rem;color:#444;margin:.3rem 0 .3rem 1rem}
table{border-collapse:collapse;margin:.8rem 0;font-size:.9rem;width:100%;table-layout:fixed}
td,th{border:1px solid #ddd;padding:.3rem .5rem;vertical-align:top;text-align:left;overflow-wrap:anywhere}
th{background:#f2f4f7}
table.errata th:nth-child(1){width:12%}table.errata th:nth-child(2),table.errata th:nth-child(3){width:36%}
table.errata th:nth-child(4){width:16%}
table.checks th:nth-child(1){width:13%}table.checks th:nth-child(2){width:27%}table.checks th:nth-child(3){width:11%}
table.notation th:nth-child(1){width:12%}table.notation th:nth-child(3){width:20%}
tr.note td{font-size:.85rem;color:#444;border-top:none}
.status{font-weight:600;white-space:nowrap}
.confirmed{color:#1a7f37}.corrected{color:#9a6700}.reconstructed{color:#6639ba}.proved{color:#0550ae}
.failed{color:#cf222e}.status.other{color:#57606a}
figure{margin:1rem 0}figure img{max-width:100%;height:auto;border:1px solid #eee}
figcaption{font-size:.9rem;color:#555}
footer.reproduce{margin-top:3rem;border-top:1px solid #ddd;padding-top:.5rem;font-size:.85rem;color:#444}
.error{background:#ffebe9}
@media (max-width:56rem){body{font-size:15px}table{font-size:.84rem}}
@page{size:A4;margin:16mm 14mm 18mm;@bottom-center{content:counter(page);font:10pt system-ui,sans-serif;color:#555}}
@media print{nav,details.code,p.see a{display:none}body{max-width:none;padding:0;font-size:10.5pt}
 .scroll,td>.cell{overflow:visible;background:none}a{color:inherit;text-decoration:none}
 section.step{break-before:page}h1,h2,h3{break-after:avoid}tr,figure,.found{break-inside:avoid}
 figure img{max-height:115mm;width:auto}}
"""

_NUMBER_TEXT = re.compile(r"(?<![\w.])(-?\d+(?:\.\d+)?)e([+-]?\d+)(?![\w.])")


def _scientific(text: str) -> str:
    """Escaped text with every number written with an exponent (1.2e-05) shown as 1.2 × 10⁻⁵."""
    from .mathml import number

    out, last = [], 0
    for m in _NUMBER_TEXT.finditer(text):
        out.append(html.escape(text[last:m.start()]))
        digits = max(1, len(m.group(1).lstrip("-").replace(".", "").lstrip("0")))
        out.append(number(float(m.group(0)), digits))
        last = m.end()
    out.append(html.escape(text[last:]))
    return "".join(out)


def _text(text: str, inline=None) -> str:
    """Prose with formulas: ``$...$`` is a formula in SymPy's syntax (:func:`.mathml.formula`),
    the rest text (``inline`` renders it, default :func:`_subject`: the paper's letters, indices, m × 10ⁿ)."""
    from .mathml import formula

    inline = inline or _subject
    pieces = text.split("$")
    if len(pieces) % 2 == 0:
        raise ValueError(f"unbalanced $ in {text!r}")
    def math(src: str) -> str:
        try:
            return formula(src)
        except (SyntaxError, TypeError, ValueError, sp_errors()) as exc:  # shown as typed, and said so
            print(f"formula not understood ({type(exc).__name__}): ${src}$", file=sys.stderr)
            return f"<code>{html.escape(src)}</code>"

    return "".join(math(p) if i % 2 else inline(p) for i, p in enumerate(pieces))


def sp_errors():
    from sympy import SympifyError

    return SympifyError


def _is_number(obj: Any) -> bool:
    return isinstance(obj, float) or type(obj).__name__ in ("mpf", "float64", "float32")


def _math(obj: Any) -> str:
    """One part of a line, a cell or a note: text (with ``$...$`` formulas), a measured number
    (3 significant digits, m × 10ⁿ), a mapping (key: value; …), or math (MathML)."""
    from ..verification.verdicts import Number
    from .mathml import number, to_mathml

    if isinstance(obj, str):
        return _text(obj)
    if isinstance(obj, Number):
        return number(obj.value, obj.digits)
    if _is_number(obj):
        return number(obj, 4)
    if isinstance(obj, dict):
        return "; ".join(f"{_math(k)}: {_math(v)}" for k, v in obj.items())
    if type(obj).__module__ == "numpy" and hasattr(obj, "tolist"):
        obj = obj.tolist()
    if isinstance(obj, (list, tuple)) and obj and all(_is_number(x) for x in obj):
        return "(" + ", ".join(number(x, 4) for x in obj) + ")"
    return to_mathml(obj)


def _rich(parts: Iterable[Any]) -> str:
    """The parts of a line or note, a text ending in "+ " before a negative term written "− term"."""
    parts, out = list(parts), []
    for j, p in enumerate(parts):
        nxt = parts[j + 1] if j + 1 < len(parts) else None
        if isinstance(p, str) and p.endswith("+ ") and _negative(nxt):
            p, parts[j + 1] = p[:-2] + "− ", -nxt
        out.append(_math(p))
    return "".join(out)


def _negative(obj: Any) -> bool:
    """A SymPy term that prints with a leading minus sign."""
    return hasattr(obj, "could_extract_minus_sign") and not obj.is_Relational and obj.could_extract_minus_sign()


def _inline(text: str) -> str:
    def prose(seg: str) -> str:
        s = _scientific(re.sub(r":(?:mod|func|class|data):`", "`", seg))
        s = re.sub(r"`([^`]+)`", r"<code>\1</code>", s)
        s = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", s)
        return re.sub(r"(?<![\w*])\*([^*\s][^*]*)\*(?![\w*])", r"<em>\1</em>", s)

    return _text(text, prose)


def markdown(text: str) -> str:
    """The little Markdown of the scripts' prose: headings, paragraphs, bullet lists, indented
    code, display formulas (a line ``$$ … $$``), inline code, formulas ``$…$``, bold and italics."""
    from .mathml import formula

    out, para, items, pre = [], [], [], []

    def flush():
        if pre:
            out.append(f"<pre>{html.escape(chr(10).join(pre))}</pre>")
            pre.clear()
        if para:
            out.append(f"<p>{_inline(' '.join(para))}</p>")
            para.clear()
        if items:
            out.append("<ul>" + "".join(f"<li>{_inline(i)}</li>" for i in items) + "</ul>")
            items.clear()

    for line in text.splitlines():
        stripped = line.strip()
        m = re.match(r"(#{1,4})\s+(.*)", stripped)
        if m:
            flush()
            level = len(m.group(1))
            out.append(f"<h{level}>{_inline(m.group(2))}</h{level}>")
        elif stripped.startswith("$$") and stripped.endswith("$$") and len(stripped) > 4:
            flush()
            body = stripped[2:-2].strip()
            out.append(f'<div class="scroll">{formula(body, display=True)}</div>')
        elif re.match(r"[-*]\s+", stripped):
            if para:
                flush()
            items.append(re.sub(r"^[-*]\s+", "", stripped))
        elif not stripped:
            if not pre:
                flush()
        elif line.startswith("    ") and not para and not items:
            pre.append(line[4:])
        elif items and line.startswith("  "):
            items[-1] += " " + stripped
        else:
            if items or pre:
                flush()
            para.append(stripped)
    flush()
    return "\n".join(out)


def _status(s: str) -> str:
    cls = s if s in STATUSES else "other"
    return f'<span class="status {cls}">{html.escape(s)}</span>'


_ERRATA_HEAD = "<tr><th>equation</th><th>printed in the paper</th><th>derived</th><th>status</th></tr>"


def _note(v) -> list:
    """The parts of a verdict's evidence: its structured ``note``, else its ``detail`` text."""
    return list(getattr(v, "note", ()) or ((v.detail,) if v.detail else ()))


def _erratum_rows(e) -> str:
    """An erratum as two table rows: printed and derived formulas with the status, then the note
    (once: a side that only repeats the note is left empty)."""
    def side(x):
        if x is None or (isinstance(x, str) and x == e.detail):
            return ""
        return f'<div class="cell">{_math(x)}</div>'

    parts = _note(e)
    note = f'<tr class="note"><td></td><td colspan="3"><div class="cell">{_rich(parts)}</div></td></tr>' if parts else ""
    return (f'<tr id="{_anchor(e.equation)}"><td>{_subject(e.equation)}</td><td>{side(e.printed)}</td>'
            f"<td>{side(e.derived)}</td><td>{_status(e.status)}</td></tr>{note}")


_WORDS = [(r"sqrt\(((?:[^()]|\([^()]*\))*)\)", r"√(\1)"), (r"\bkappa\^2\b", "κ²"), (r"\bkappa\b", "κ"), (r"\bomega_([xyz])\b", r"ω_\1"),
          (r"\bomega\b", "ω"), (r"\balpha\b", "α"), (r"\bmu\b", "μ"), (r"\btau\*", "τ*"), (r"\btau\b", "τ"),
          (r"\btheta\*", "θ*"), (r"\bpi\b", "π"), (r"->", "→"), (r">=", "≥"), (r"<=", "≤"), (r"\boo\b", "∞"),
          (r"\b2F1\b", "₂F₁"), (r"\bu0\b", "u₀"), (r"\bv0\b", "v₀"), (r"\bk0\b", "k₀"), (r"k²", "k²"),
          (r"\b([A-Za-zα-ω])_pm\b", r"\1±"), (r"\bmoment_about_ic\b", "M_h")]

#: a letter with an index written ``M_h``, ``v_x``, ``M_f^h`` (applied to escaped text)
_INDEX = re.compile(r"(?<![\w&])([A-Za-zα-ω])_([A-Za-z0-9]{1,3})(?:\^([A-Za-z0-9]{1,2}))?\b")


def _subject(name: str) -> str:
    """A check's name as a reader sees it: its ASCII spellings of symbols (mu, tau*, sqrt(…),
    ->) in the paper's letters."""
    for pattern, repl in _WORDS:
        name = re.sub(pattern, repl, name)
    return _INDEX.sub(lambda m: f"{m.group(1)}<sub>{m.group(2)}</sub>" + (f"<sup>{m.group(3)}</sup>" if m.group(3) else ""),
                      _scientific(name))


def _anchor(name: str) -> str:
    return "v-" + re.sub(r"[^A-Za-z0-9]+", "-", name).strip("-")


def _checks_table(records) -> str:
    """Records of ``contensou-sym verify``: equation, check, status, evidence."""
    rows = "".join(f"<tr><td>{_subject(r.equation)}</td><td>{_subject(r.subject)}</td>"
                   f'<td>{_status(r.status)}</td><td><div class="cell">{_rich(_note(r))}</div></td></tr>'
                   for r in records)
    return ('<table class="checks"><tr><th>equation</th><th>check (contensou-sym verify)</th>'
            f"<th>status</th><th>evidence</th></tr>{rows}</table>")


@dataclass
class _Context:
    errata: list
    records: list
    figures_dir: Path
    drawn: set = field(default_factory=set)


def _verdict_rows(patterns: Sequence[str], ctx: _Context) -> tuple[list, list]:
    rows_e = [e for e in ctx.errata if display.matches(patterns, e.equation, e.subject)]
    printed_names = {f"printed {e.equation}" for e in rows_e}
    rows_c = [r for r in ctx.records if display.matches(patterns, r.equation, r.subject)
              and r.subject not in printed_names]
    if not rows_e and not rows_c:
        raise ValueError(f"verdicts{tuple(patterns)}: no erratum and no check matches")
    return rows_e, rows_c


def _verdict_block(rows_e: list, rows_c: list) -> str:
    parts = []
    if rows_e:
        parts.append(f'<table class="errata">{_ERRATA_HEAD}')
        parts.extend(_erratum_rows(e) for e in rows_e)
        parts.append("</table>")
    if rows_c:
        parts.append(_checks_table(rows_c))
    return "\n".join(parts)


def _figure_block(name: str, ctx: _Context) -> str:
    from . import plots

    file = f"{name}.svg"
    if name not in ctx.drawn:
        plots.draw(name, str(ctx.figures_dir / file))
        ctx.drawn.add(name)
    caption = " ".join((plots.FIGURES[name].__doc__ or name).split())
    return (f'<figure><img src="figures/{file}" alt="{html.escape(caption.replace("$", ""))}">'
            f"<figcaption>{_text(caption)}</figcaption></figure>")


def _table(header, rows) -> str:
    head = "".join(f"<th>{_text(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f'<td><div class="cell">{_math(c)}</div></td>' for c in r) + "</tr>"
                   for r in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def _item(kind: str, payload: Any, ctx: _Context, found: list) -> str:
    if kind == "line":
        return '<p class="out scroll">' + " ".join(_math(p) for p in payload) + "</p>"
    if kind == "table":
        return _table(*payload)
    if kind == "verdicts":
        rows_e, rows_c = _verdict_rows(payload, ctx)
        n = len(found) + 1
        found.append((n, rows_e, rows_c))
        statuses = [e.status for e in rows_e] + [r.status for r in rows_c]
        eqs = list(dict.fromkeys(e.equation.split(" ")[0] for e in rows_e + rows_c))
        return (f'<p class="see">The checks of {_subject(", ".join(eqs[:6]))}{" …" if len(eqs) > 6 else ""}: '
                f'{_counts(statuses)} (<a href="#found-{n}">what they found</a>).</p>')
    if kind == "figure":
        return _figure_block(payload, ctx)
    if kind == "code":
        return f'<pre class="code listing">{html.escape(payload)}</pre>'
    raise ValueError(f"unknown display item {kind!r}")


def _page(title: str, body: str, nav: str, foot: str = "") -> str:
    return (f'<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
            f'<meta name="viewport" content="width=device-width, initial-scale=1">\n'
            f"<title>{html.escape(title.replace('$', ''))}</title>\n<style>{_CSS}</style>\n</head>\n<body>\n"
            f"<nav>{nav}</nav>\n<main>\n{body}\n</main>\n{foot}</body>\n</html>\n")


def _code_cell(text: str) -> str:
    lines = text.count("\n") + 1
    return (f'<details class="code"><summary>Python ({lines} line{"s" if lines > 1 else ""})</summary>'
            f'<pre class="code">{html.escape(text)}</pre></details>')


def _render_step(step: Step, ctx: _Context) -> tuple[str, list[str]]:
    """A step page: the lead (what the step derives and why: the first Markdown cell), a line
    on what its checks found, the derivation (prose, outputs, figures; code folded), then the
    verdicts themselves."""
    found: list = []
    out, lead = [], ""
    for i, (kind, text, items) in enumerate(step.cells):
        if kind == "markdown":
            if i == 0:
                lead = markdown(text)
            else:
                out.append(markdown(text))
            continue
        out.append(_code_cell(text))
        out.extend(_item(k, p, ctx, found) for k, p in items)
    statuses = [x.status for _, rows_e, rows_c in found for x in rows_e + rows_c]
    if step.error:
        statuses.append("failed")
        out.append(f'<h2>This step failed</h2><pre class="error">{html.escape(step.error)}</pre>')
    summary = (f'<p class="found">What the checks found: {_counts(statuses)} '
               f'(<a href="#checks">the verdicts</a>, <a href="errata.html">all errata</a>).</p>') if found else ""
    checks = ['<h2 id="checks">What the checks found</h2>']
    for n, rows_e, rows_c in found:
        eqs = list(dict.fromkeys(x.equation for x in rows_e + rows_c))
        checks.append(f'<h3 id="found-{n}">{_subject("; ".join(eqs[:4]))}{" …" if len(eqs) > 4 else ""}</h3>')
        checks.append(_verdict_block(rows_e, rows_c))
    body = (f'<div class="lead">{lead}\n{summary}</div>\n<section class="derivation">\n' + "\n".join(out)
            + "\n</section>\n" + ("<section class=\"checks\">\n" + "\n".join(checks) + "\n</section>" if found else ""))
    return body, statuses


def _counts(statuses: Iterable[str]) -> str:
    st = list(statuses)
    known = [s for s in STATUSES if st.count(s)] + sorted({s for s in st if s not in STATUSES})
    return ", ".join(f"{st.count(s)} {s}" for s in known)


def _errata_page(ctx: _Context) -> str:
    rows = [e for e in ctx.errata if e.status != "confirmed"]
    checks = [r for r in ctx.records if r.status in ("corrected", "reconstructed", "failed")
              and not r.subject.startswith("printed ")]
    body = ["<h1>Errata: what the derivation corrects</h1>",
            f"<p>Every printed formula of the paper is compared with its derivation; "
            f"{len(ctx.errata)} formulas: {_counts(e.status for e in ctx.errata)}. "
            "The ones that are not confirmed as printed, and the claims that the checks correct:</p>",
            f'<table class="errata">{_ERRATA_HEAD}']
    body.extend(_erratum_rows(e) for e in rows)
    body.append("</table><h2>Claims corrected by the checks</h2>")
    body.append(_checks_table(checks))
    return "\n".join(body)


def _notation_page() -> str:
    """Every symbol of :mod:`contensou_sym.symbols`: the symbol, its meaning, where the paper
    introduces it."""
    from . import notation

    rows = "".join(f"<tr><td>{_math(sym)}</td><td>{_subject(meaning)}</td><td>{html.escape(where)}</td></tr>"
                   for sym, meaning, where in notation.symbols())
    proofs = "".join(f"<tr><td>{_text('$' + letters + '$')}</td><td>{_text(meaning)}</td><td>{html.escape(where)}</td></tr>"
                     for letters, meaning, where in notation.PROOFS)
    return ("<h1>Notation</h1><p>The one symbol table of the package (<code>contensou_sym.symbols</code>): "
            "every symbol of the derivations, what it means, and the equation or section of the paper "
            "that introduces it. The paper reuses letters in section 2 with new meanings; the table says so "
            "where it does.</p>"
            f'<table class="notation"><tr><th>symbol</th><th>meaning</th><th>equation</th></tr>{rows}</table>'
            "<h2>In the proofs</h2><p>The letters of step 11, local to the proofs "
            "(<code>contensou_sym.proofs</code>).</p>"
            f'<table class="notation"><tr><th>symbol</th><th>meaning</th><th>step</th></tr>{proofs}</table>')


def _footer(command: str, source: str) -> str:
    return (f'<footer class="reproduce">Reproduce this page: <code>{html.escape(command)}</code> '
            f"(contensou-sym, source hash <code>{html.escape(source)}</code>).</footer>\n")


def build(out_dir: str | Path, only: str | None = None, stream=None, pdf: bool = False) -> int:
    r"""Run the scripts (those whose name matches the glob ``only``, or all) and write the site to
    ``out_dir``: the pages, the figures, the math font, ``formulas.tex``, and with ``pdf`` the whole
    reference as ``contensou-sym.pdf``; progress on ``stream`` (stderr); exit code 1 if a step
    failed (or the PDF could not be printed), 2 if none matched.

    >>> import tempfile
    >>> from unittest import mock
    >>> with tempfile.TemporaryDirectory() as folder:          # one tiny script; no checks, no errata
    ...     script = Path(folder) / "01_demo.py"
    ...     _ = script.write_text("# %% [markdown]\n# # 1. A demo\n# %%\nprint(6 * 7)\n", encoding="utf-8")
    ...     with mock.patch("contensou_sym.teach.report.scripts", return_value=[script]):
    ...         with mock.patch("contensou_sym.verification.verify.records", return_value=[]):
    ...             with mock.patch("contensou_sym.verification.paper.errata", return_value=[]):
    ...                 code = build(Path(folder) / "site", stream=io.StringIO())
    ...     written = sorted(p.name for p in (Path(folder) / "site").iterdir())
    >>> code, written
    (0, ['01_demo.html', 'errata.html', 'figures', 'fonts', 'formulas.tex', 'index.html', 'notation.html'])
    """
    from .. import __version__
    from ..verification import paper, verify
    from . import latex

    stream = sys.stderr if stream is None else stream
    todo = [p for p in scripts() if only is None or display.matches([only], p.stem)]
    if not todo:
        print(f"no derivation script matches {only!r}", file=stream)
        return 2
    out = Path(out_dir)
    (out / "figures").mkdir(parents=True, exist_ok=True)
    _copy_fonts(out / "fonts")
    records = verify.records(stream=stream)
    source = verify.source_hash()
    ctx = _Context(list(paper.errata(*paper.parts())), records, out / "figures")
    nav = ('<a href="index.html">contents</a>' + "".join(f'<a href="{p.stem}.html">{p.stem[:2]}</a>' for p in scripts())
           + '<a href="errata.html">errata</a><a href="notation.html">notation</a>')
    pages, failed = [], 0
    for i, path in enumerate(todo, 1):
        print(f"[{i}/{len(todo)}] {path.stem} ...", end="", file=stream, flush=True)
        step = run_step(path)
        body, statuses = _render_step(step, ctx)
        foot = _footer(f"contensou-sym report --only {step.name}", source)
        (out / f"{step.name}.html").write_text(_page(step.title, body, nav, foot), encoding="utf-8")
        failed += bool(step.error)
        pages.append((step, statuses, body))
        print(f" {'FAILED' if step.error else 'ok'} in {step.seconds:.1f} s", file=stream, flush=True)
    whole = _footer("contensou-sym report", source)
    errata_body = _errata_page(ctx)
    notation_body = _notation_page()
    (out / "errata.html").write_text(_page("Errata", errata_body, nav, whole), encoding="utf-8")
    (out / "notation.html").write_text(_page("Notation", notation_body, nav, whole), encoding="utf-8")
    (out / "formulas.tex").write_text(latex.formulas_tex(ctx.errata, source, latex.proved_bounds()), encoding="utf-8")
    index = ["<h1>The Contensou–Zhuravlev friction model, worked step by step</h1>",
             f"<p>A derivation of {html.escape(PAPER)} with contensou-sym {html.escape(__version__)} "
             f"(source {source}): every formula derived with SymPy, every printed formula "
             "compared with its derivation, every number checked against an independent mpmath reference "
             "by <code>contensou-sym verify</code>. Each step says what it derives and why, derives it "
             "(the code of each cell is folded under it), and ends with what the checks found.</p>",
             "<table><tr><th>step</th><th>verdicts on this page</th></tr>"]
    for step, statuses, _ in pages:
        index.append(f'<tr><td><a href="{step.name}.html">{_inline(step.title)}</a></td>'
                     f"<td>{'FAILED; ' if step.error else ''}{_counts(statuses)}</td></tr>")
    index.append(f'</table><p><a href="errata.html">Errata</a>: {_counts(e.status for e in ctx.errata)} '
                 f"among the {len(ctx.errata)} printed formulas; the {len(records)} checks of "
                 f"<code>contensou-sym verify</code>: {_counts(r.status for r in records)}. "
                 f'<a href="notation.html">Notation</a>: every symbol, its meaning, its equation. '
                 f'<a href="formulas.tex">formulas.tex</a>: every derived formula as LaTeX, labelled with '
                 f"its equation and status.</p>")
    (out / "index.html").write_text(_page("contensou-sym: the worked solution", "\n".join(index), nav, whole),
                                    encoding="utf-8")
    print(f"report written to {out / 'index.html'}", file=stream)
    if pdf:
        from . import pdf as pdf_mod

        chapters = [(step.name, _inline(step.title), body) for step, _, body in pages]
        chapters += [("errata", "Errata", errata_body), ("notation", "Notation", notation_body)]
        try:
            path = pdf_mod.write_pdf(out, chapters, _page, source)
        except (OSError, RuntimeError) as exc:
            print(f"the PDF was not written: {exc}", file=stream)
            return 1
        print(f"PDF written to {path}", file=stream)
    return 1 if failed else 0


def _copy_fonts(folder: Path) -> None:
    """The math font and its license, from the package's data into the site."""
    folder.mkdir(parents=True, exist_ok=True)
    src = resources.files("contensou_sym") / "teach" / "fonts"
    for name in (FONT, "OFL.txt"):
        target = folder / name
        data = (src / name).read_bytes()
        if not target.is_file() or target.read_bytes() != data:
            target.write_bytes(data)


def run(out_dir: str = "report", only: str | None = None, pdf: bool = False) -> int:
    """The ``contensou-sym report`` command.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     run(folder, only="no-such-step")    # 2: no derivation script matches (said on stderr)
    2
    """
    return build(out_dir, only, pdf=pdf)
