"""``contensou-sym report --pdf``: the whole reference as one PDF, printed by headless Chromium.

The pages of the site are joined into one document (``print.html`` beside them, so that the
figures and the math font load from the site): a title page, a contents page, then every step,
the errata and the notation, each starting on a new page; the print stylesheet of the site
numbers the pages (CSS ``@page`` margin boxes) and folds the code away.  The page on which each
chapter starts is read from a first print (the page of the named destination that Chromium writes
for each chapter's anchor), and the contents page of the second print gives it.
"""

from __future__ import annotations

import html
import re
import shutil
import subprocess
import tempfile
import zlib
from pathlib import Path
from typing import Callable, Sequence

__all__ = ["chromium", "print_to_pdf", "write_pdf", "chapter_pages", "page_count", "undated"]


def chromium() -> str | None:
    """The Chromium executable on PATH (``chromium``, ``chromium-browser``), or None.

    >>> chromium() is None or Path(chromium()).name.startswith("chromium")
    True
    """
    return shutil.which("chromium") or shutil.which("chromium-browser")


def print_to_pdf(page: Path, target: Path, timeout: float = 300) -> None:
    """Print the HTML file ``page`` to ``target`` with headless Chromium (no network, no header or
    footer of its own: the page numbers are the stylesheet's).

    >>> print_to_pdf(Path("report/print.html"), Path("report/contensou-sym.pdf"))   # doctest: +SKIP
    """
    exe = chromium()
    if exe is None:
        raise RuntimeError("the PDF needs Chromium (Debian package 'chromium')")
    with tempfile.TemporaryDirectory() as profile:
        flags = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-sync",
                 "--disable-background-networking", "--disable-component-update", "--disable-quic",
                 f"--user-data-dir={profile}", "--no-pdf-header-footer", "--generate-pdf-document-outline",
                 "--virtual-time-budget=20000", f"--print-to-pdf={target}"]
        proc = subprocess.run([exe, *flags, page.resolve().as_uri()], capture_output=True, text=True,
                              timeout=timeout)
    if proc.returncode != 0 or not target.is_file():
        raise RuntimeError(f"Chromium could not print {page.name}: {proc.stderr[-500:]}")


def _objects(data: bytes) -> dict[int, bytes]:
    """The indirect objects of a PDF by number, with the object streams unpacked."""
    objs = {int(m.group(1)): m.group(2) for m in re.finditer(rb"(\d+) 0 obj\s*(.*?)endobj", data, re.S)}
    for body in list(objs.values()):
        if b"/Type /ObjStm" not in body or b"/FlateDecode" not in body:
            continue
        head, _, stream = body.partition(b"stream")
        stream = zlib.decompress(stream.lstrip(b"\r\n").rsplit(b"endstream", 1)[0])
        first = int(re.search(rb"/First (\d+)", head).group(1))
        nums = [int(x) for x in stream[:first].split()]
        pairs = list(zip(nums[::2], nums[1::2]))
        for j, (num, off) in enumerate(pairs):
            end = first + pairs[j + 1][1] if j + 1 < len(pairs) else len(stream)
            objs.setdefault(num, stream[first + off:end])
    return objs


def _page_order(objs: dict[int, bytes]) -> list[int]:
    """The page objects in document order (walking /Pages /Kids from the root)."""
    root = next(n for n, b in objs.items() if re.search(rb"/Type\s*/Pages\b", b) and b"/Parent" not in b)
    order = []

    def walk(n: int) -> None:
        body = objs[n]
        if re.search(rb"/Type\s*/Pages\b", body):
            kids = re.search(rb"/Kids\s*\[(.*?)\]", body, re.S).group(1)
            for ref in re.findall(rb"(\d+) 0 R", kids):
                walk(int(ref))
        else:
            order.append(n)

    walk(root)
    return order


def page_count(pdf: Path) -> int:
    """The number of pages of a PDF.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:   # a page tree of one page
    ...     one = Path(folder) / "one.pdf"
    ...     _ = one.write_bytes(b"1 0 obj << /Type /Pages /Kids [2 0 R] >> endobj 2 0 obj << /Type /Page >> endobj")
    ...     page_count(one)
    1
    """
    return len(_page_order(_objects(pdf.read_bytes())))


def chapter_pages(pdf: Path, anchors: Sequence[str]) -> dict[str, int]:
    """The page (from 1) of each named destination ``anchors`` that the PDF holds.

    >>> import tempfile
    >>> pdf = (b"1 0 obj << /Type /Catalog /Pages 2 0 R /Dests << /ch-b [4 0 R /XYZ 0 0 0] >> >> endobj "
    ...        b"2 0 obj << /Type /Pages /Kids [3 0 R 4 0 R] /Count 2 >> endobj "
    ...        b"3 0 obj << /Type /Page /Parent 2 0 R >> endobj 4 0 obj << /Type /Page /Parent 2 0 R >> endobj")
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     _ = (Path(folder) / "a.pdf").write_bytes(pdf)
    ...     chapter_pages(Path(folder) / "a.pdf", ["ch-a", "ch-b"])
    {'ch-b': 2}
    """
    objs = _objects(pdf.read_bytes())
    order = {n: i + 1 for i, n in enumerate(_page_order(objs))}
    text = b"\n".join(objs.values())
    out = {}
    for a in anchors:
        m = re.search(rb"\(" + re.escape(a.encode()) + rb"\)\s*\[\s*(\d+) 0 R", text) or \
            re.search(rb"/" + re.escape(a.encode()) + rb"\s*\[\s*(\d+) 0 R", text)
        if m and int(m.group(1)) in order:
            out[a] = order[int(m.group(1))]
    return out


def _scoped(name: str, body: str, names: set[str]) -> str:
    """A page's body inside the one document: its ids prefixed with its name, links to the other
    pages turned into links to their chapters."""
    body = re.sub(r'id="([^"]+)"', lambda m: f'id="{name}-{m.group(1)}"', body)
    body = re.sub(r'href="#([^"]+)"', lambda m: f'href="#{name}-{m.group(1)}"', body)
    return re.sub(r'href="([\w.-]+)\.html(?:#([^"]*))?"',
                  lambda m: (f'href="#{m.group(1)}-{m.group(2)}"' if m.group(2) else f'href="#ch-{m.group(1)}"')
                  if m.group(1) in names else m.group(0), body)


def write_pdf(out: Path, chapters: Sequence[tuple[str, str, str]], page: Callable[..., str], source: str) -> Path:
    """Print ``chapters`` ((name, title as HTML, body) of the site's pages, in order) as
    ``out``/contensou-sym.pdf.

    >>> write_pdf(Path("report"), [("01_intro", "1. Intro", "<p>…</p>")], page, "0123abcd")   # doctest: +SKIP
    PosixPath('report/contensou-sym.pdf')
    """
    names = {n for n, _, _ in chapters}

    def document(numbers: dict[str, int]) -> str:
        rows = "".join(f'<tr><td><a href="#ch-{n}">{t}</a></td>'
                       f'<td class="pg">{numbers.get(f"ch-{n}", "")}</td></tr>' for n, t, _ in chapters)
        head = ('<section class="title"><h1>The Contensou–Zhuravlev friction model, worked step by step</h1>'
                f"<p>The teaching reference of contensou-sym (source {html.escape(source)}), printed from "
                '<code>contensou-sym report --pdf</code>.</p><p><a href="#ch-contents">Contents</a></p></section>'
                '<section class="step" id="ch-contents"><h1>Contents</h1>'
                f'<table class="contents">{rows}</table></section>')
        body = "".join(f'<section class="step" id="ch-{n}">{_scoped(n, b, names)}</section>' for n, _, b in chapters)
        extra = ("<style>table.contents td{border:none;padding:.15rem 0}table.contents td.pg{text-align:right;"
                 "width:3rem}section.title{padding-top:30vh;text-align:center}</style>")
        return page("contensou-sym: the worked solution", extra + head + body, "")

    doc = out / "print.html"
    target = out / "contensou-sym.pdf"
    doc.write_text(document({}), encoding="utf-8")
    print_to_pdf(doc, target)
    anchors = [f"ch-{n}" for n, _, _ in chapters]
    numbers = chapter_pages(target, anchors)
    doc.write_text(document(numbers), encoding="utf-8")
    print_to_pdf(doc, target)
    if chapter_pages(target, anchors) != numbers:
        raise RuntimeError("the chapters moved between the two prints")
    target.write_bytes(undated(target.read_bytes()))
    return target


def undated(data: bytes) -> bytes:
    """A PDF with its creation and modification dates set to 1970-01-01 (same length, so that the
    cross-reference offsets hold): two prints of the same pages are then the same bytes.

    >>> undated(b"<</CreationDate (D:20261222085755+00'00') /ModDate (D:20261222085755+00'00')>>")
    b"<</CreationDate (D:19700101000000+00'00') /ModDate (D:19700101000000+00'00')>>"
    """
    return re.sub(rb"/(CreationDate|ModDate) \(D:\d{14}", lambda m: m.group(0)[:-14] + b"19700101000000", data)
