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

_CSS = """
body{font:16px/1.5 system-ui,sans-serif;max-width:62rem;margin:0 auto;padding:0 1rem 4rem;color:#1d1d1f}
nav{font-size:.9rem;padding:.6rem 0;border-bottom:1px solid #ddd;margin-bottom:1rem}
nav a{margin-right:.8rem}
h1{font-size:1.6rem}h2{font-size:1.25rem;margin-top:2rem}h3{font-size:1.05rem}
pre{background:#f6f8fa;padding:.6rem .8rem;overflow-x:auto;font-size:.82rem;line-height:1.35}
pre.code{border-left:3px solid #9ab}
p.out{margin:.3rem 0 .3rem 1rem}
math{font-size:1.08em;math-style:normal}
tr.note td{font-size:.85rem;color:#444;border-top:none}
table{border-collapse:collapse;margin:.8rem 0;font-size:.9rem}
td,th{border:1px solid #ddd;padding:.3rem .5rem;vertical-align:top;text-align:left}
th{background:#f2f4f7}
table.errata,table.checks{width:100%;table-layout:fixed}
table.errata td,table.checks td{overflow-x:auto;overflow-wrap:anywhere}
table.errata th:nth-child(1){width:12%}table.errata th:nth-child(2),table.errata th:nth-child(3){width:36%}
table.errata th:nth-child(4){width:16%}
table.checks th:nth-child(1){width:13%}table.checks th:nth-child(2){width:30%}table.checks th:nth-child(3){width:12%}
.status{font-weight:600;white-space:nowrap}
.confirmed{color:#1a7f37}.corrected{color:#9a6700}.reconstructed{color:#6639ba}.proved{color:#0550ae}.failed{color:#cf222e}
figure{margin:1rem 0}figure img{max-width:100%;height:auto;border:1px solid #eee}
figcaption{font-size:.9rem;color:#555}
.error{background:#ffebe9}
"""


def _math(obj: Any) -> str:
    """MathML of a formula; text for what SymPy cannot read."""
    from .mathml import to_mathml

    if isinstance(obj, str):
        return html.escape(obj)
    if isinstance(obj, dict):
        return "; ".join(f"{html.escape(str(k))}: {_math(v)}" for k, v in obj.items())
    try:
        return to_mathml(obj)
    except Exception:  # noqa: BLE001 - e.g. a number SymPy will not sympify: show its text
        return f"<code>{html.escape(str(obj))}</code>"


def _inline(text: str) -> str:
    s = html.escape(re.sub(r":(?:mod|func|class|data):`", "`", text))
    s = re.sub(r"`([^`]+)`", r"<code>\1</code>", s)
    s = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", s)
    s = re.sub(r"(?<![\w*])\*([^*\s][^*]*)\*(?![\w*])", r"<em>\1</em>", s)
    return s


def markdown(text: str) -> str:
    """The little Markdown of the scripts' prose: headings, paragraphs, bullet lists, indented
    code, inline code, bold and italics."""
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
    return f'<span class="status {s}">{s}</span>'


_ERRATA_HEAD = "<tr><th>equation</th><th>printed in the paper</th><th>derived</th><th>status</th></tr>"


def _erratum_rows(e) -> str:
    """An erratum as two table rows: printed and derived formulas with the status, then the note."""
    def side(x):
        return _math(x) if x is not None else ""

    note = f'<tr class="note"><td></td><td colspan="3">{html.escape(e.detail)}</td></tr>' if e.detail else ""
    return (f"<tr><td>{html.escape(e.equation)}</td><td>{side(e.printed)}</td><td>{side(e.derived)}</td>"
            f"<td>{_status(e.status)}</td></tr>{note}")


def _checks_table(records) -> str:
    """Records of ``contensou-sym verify``: equation, check, status, evidence."""
    rows = "".join(f"<tr><td>{html.escape(r.equation)}</td><td>{html.escape(r.subject)}</td>"
                   f"<td>{_status(r.status)}</td><td>{html.escape(r.detail)}</td></tr>" for r in records)
    return ('<table class="checks"><tr><th>equation</th><th>check (contensou-sym verify)</th>'
            f"<th>status</th><th>evidence</th></tr>{rows}</table>")


@dataclass
class _Context:
    errata: list
    records: list
    figures_dir: Path
    drawn: set = field(default_factory=set)


def _verdict_block(patterns: Sequence[str], ctx: _Context) -> tuple[str, list[str]]:
    rows_e = [e for e in ctx.errata if display.matches(patterns, e.equation, e.subject)]
    printed_names = {f"printed {e.equation}" for e in rows_e}
    rows_c = [r for r in ctx.records if display.matches(patterns, r.equation, r.subject)
              and r.subject not in printed_names]
    statuses = [e.status for e in rows_e] + [r.status for r in rows_c]
    parts = []
    if rows_e:
        parts.append(f'<table class="errata">{_ERRATA_HEAD}')
        parts.extend(_erratum_rows(e) for e in rows_e)
        parts.append("</table>")
    if rows_c:
        parts.append(_checks_table(rows_c))
    if not parts:
        raise ValueError(f"verdicts{tuple(patterns)}: no erratum and no check matches")
    return "\n".join(parts), statuses


def _figure_block(name: str, ctx: _Context) -> str:
    from . import plots

    file = f"{name}.svg"
    if name not in ctx.drawn:
        plots.draw(name, str(ctx.figures_dir / file))
        ctx.drawn.add(name)
    caption = " ".join((plots.FIGURES[name].__doc__ or name).split())
    return (f'<figure><img src="figures/{file}" alt="{html.escape(caption)}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def _item(kind: str, payload: Any, ctx: _Context, statuses: list[str]) -> str:
    if kind == "line":
        return '<p class="out">' + " ".join(_math(p) for p in payload) + "</p>"
    if kind == "table":
        header, rows = payload
        head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
        body = "".join("<tr>" + "".join(f"<td>{_math(c)}</td>" for c in r) + "</tr>" for r in rows)
        return f"<table><tr>{head}</tr>{body}</table>"
    if kind == "verdicts":
        block, st = _verdict_block(payload, ctx)
        statuses.extend(st)
        return block
    if kind == "figure":
        return _figure_block(payload, ctx)
    if kind == "code":
        return f"<pre>{html.escape(payload)}</pre>"
    raise ValueError(f"unknown display item {kind!r}")


def _page(title: str, body: str, nav: str) -> str:
    return (f'<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
            f'<meta name="viewport" content="width=device-width, initial-scale=1">\n'
            f"<title>{html.escape(title)}</title>\n<style>{_CSS}</style>\n</head>\n<body>\n"
            f"<nav>{nav}</nav>\n<main>\n{body}\n</main>\n</body>\n</html>\n")


def _render_step(step: Step, ctx: _Context) -> tuple[str, list[str]]:
    statuses: list[str] = []
    out = []
    for kind, text, items in step.cells:
        if kind == "markdown":
            out.append(markdown(text))
            continue
        out.append(f'<pre class="code">{html.escape(text)}</pre>')
        out.extend(_item(k, p, ctx, statuses) for k, p in items)
    if step.error:
        statuses.append("failed")
        out.append(f'<h2>This step failed</h2><pre class="error">{html.escape(step.error)}</pre>')
    return "\n".join(out), statuses


def _counts(statuses: Iterable[str]) -> str:
    st = list(statuses)
    return ", ".join(f"{st.count(s)} {s}" for s in STATUSES if st.count(s))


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


def build(out_dir: str | Path, only: str | None = None, stream=None) -> int:
    r"""Run the scripts (those whose name matches the glob ``only``, or all) and write the site to
    ``out_dir``; progress on ``stream`` (stderr); exit code 1 if a step failed, 2 if none matched.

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
    (0, ['01_demo.html', 'errata.html', 'figures', 'index.html'])
    """
    from .. import __version__
    from ..verification import paper, verify

    stream = sys.stderr if stream is None else stream
    todo = [p for p in scripts() if only is None or display.matches([only], p.stem)]
    if not todo:
        print(f"no derivation script matches {only!r}", file=stream)
        return 2
    out = Path(out_dir)
    (out / "figures").mkdir(parents=True, exist_ok=True)
    records = verify.records(stream=stream)
    ctx = _Context(list(paper.errata(*paper.parts())), records, out / "figures")
    nav = '<a href="index.html">contents</a>' + "".join(
        f'<a href="{p.stem}.html">{p.stem[:2]}</a>' for p in scripts()) + '<a href="errata.html">errata</a>'
    pages, failed = [], 0
    for i, path in enumerate(todo, 1):
        print(f"[{i}/{len(todo)}] {path.stem} ...", end="", file=stream, flush=True)
        step = run_step(path)
        body, statuses = _render_step(step, ctx)
        (out / f"{step.name}.html").write_text(_page(step.title, body, nav), encoding="utf-8")
        failed += bool(step.error)
        pages.append((step, statuses))
        print(f" {'FAILED' if step.error else 'ok'} in {step.seconds:.1f} s", file=stream, flush=True)
    (out / "errata.html").write_text(_page("Errata", _errata_page(ctx), nav), encoding="utf-8")
    index = ["<h1>The Contensou–Zhuravlev friction model, worked step by step</h1>",
             f"<p>A derivation of {html.escape(PAPER)} with contensou-sym {html.escape(__version__)} "
             f"(source {verify.source_hash()}): every formula derived with SymPy, every printed formula "
             "compared with its derivation, every number checked against an independent mpmath reference "
             "by <code>contensou-sym verify</code>.</p>",
             "<table><tr><th>step</th><th>verdicts on this page</th></tr>"]
    for step, statuses in pages:
        index.append(f'<tr><td><a href="{step.name}.html">{html.escape(step.title)}</a></td>'
                     f"<td>{'FAILED; ' if step.error else ''}{_counts(statuses)}</td></tr>")
    index.append(f'</table><p><a href="errata.html">Errata</a>: {_counts(e.status for e in ctx.errata)} '
                 f"among the {len(ctx.errata)} printed formulas; the {len(records)} checks of "
                 f"<code>contensou-sym verify</code>: {_counts(r.status for r in records)}.</p>")
    (out / "index.html").write_text(_page("contensou-sym: the worked solution", "\n".join(index), nav),
                                    encoding="utf-8")
    print(f"report written to {out / 'index.html'}", file=stream)
    return 1 if failed else 0


def run(out_dir: str = "report", only: str | None = None) -> int:
    """The ``contensou-sym report`` command.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     run(folder, only="no-such-step")    # 2: no derivation script matches (said on stderr)
    2
    """
    return build(out_dir, only)
