"""The teaching reference: ``contensou-sym report`` writes a static, offline, deterministic site in
which every step of the paper is shown with its formulas rendered (MathML), every printed formula
beside the derived one with its computed verdict, and every check of ``verify``."""

from __future__ import annotations

import html.parser
import io
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from contensou_sym import display, paper, report, verify
from contensou_sym.mathml import to_mathml

EQUATIONS = [f"(1.{i})" for i in range(1, 7)] + [f"(2.{i})" for i in range(1, 9)]
# TeX that must never reach a reader: commands and braced scripts
RAW_TEX = re.compile(r"\\(frac|left|right|sqrt|operatorname|mathrm|cdot|quad|begin|end|dot|int|le|ge|"
                     r"approx|infty|tau|theta|mu|sigma|varepsilon|pi)\b|[\^_]\{|\$")


class _Text(html.parser.HTMLParser):
    """The text a reader sees as prose and formulas: all but <style> and the scripts' source
    code (<pre class="code">, Python, where ``Q_{n}`` is an f-string and not TeX)."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.parts, self._skip, self._stack = [], 0, []

    def handle_starttag(self, tag, attrs):
        if tag in ("meta", "img", "br", "hr", "link", "input"):
            return
        skip = tag in ("style", "script") or (tag == "pre" and ("class", "code") in attrs)
        self._stack.append(skip)
        self._skip += skip

    def handle_endtag(self, tag):
        if self._stack:
            self._skip -= self._stack.pop()

    def handle_data(self, data):
        if not self._skip:
            self.parts.append(data)


def visible_text(page: str) -> str:
    p = _Text()
    p.feed(page)
    return " ".join(p.parts)


def build_site(out: Path) -> Path:
    log = out.parent / f"{out.name}.log"
    with open(log, "w", encoding="utf-8") as fh:
        rc = report.build(out, stream=fh)
    assert rc == 0, log.read_text()
    return out


def pages(site: Path) -> dict[str, str]:
    return {p.name: p.read_text(encoding="utf-8") for p in sorted(site.glob("*.html"))}


def _a_page_per_step_an_index_and_errata(site):
    names = set(pages(site))
    assert {"index.html", "errata.html"} <= names
    assert {f"{p.stem}.html" for p in report.scripts()} <= names
    index = pages(site)["index.html"]
    for p in report.scripts():
        assert f'href="{p.stem}.html"' in index


def _every_equation_number_of_the_paper_is_cited(site):
    text = " ".join(visible_text(t) for n, t in pages(site).items() if n not in ("index.html", "errata.html"))
    missing = [e for e in EQUATIONS if e not in text]
    assert not missing


def _every_printed_formula_is_shown_with_its_computed_verdict(site):
    steps = " ".join(t for n, t in pages(site).items() if n not in ("index.html", "errata.html"))
    for e in paper.errata(*paper.parts()):
        shown = re.findall(rf'<tr><td>{re.escape(_esc(e.equation))}</td>.*?<span class="status (\w+)">', steps)
        assert shown and set(shown) == {e.status}, (e.equation, shown)
        assert _esc(e.detail) in steps, e.equation


def _every_check_of_verify_is_shown_on_a_step_page(site):
    steps = " ".join(t for n, t in pages(site).items() if n not in ("index.html", "errata.html"))
    errata = {f"printed {e.equation}" for e in paper.errata(*paper.parts())}
    missing = [r.subject for r in verify.records() if r.subject not in errata and
               f"<td>{_esc(r.subject)}</td>" not in steps]
    assert not missing


def _errata_page_lists_every_correction(site):
    page = pages(site)["errata.html"]
    for e in paper.errata(*paper.parts()):
        if e.status != "confirmed":
            assert _esc(e.detail) in page, e.equation


def _no_raw_tex_is_visible(site):
    for name, page in pages(site).items():
        found = RAW_TEX.search(visible_text(page))
        assert found is None, f"{name}: {visible_text(page)[max(0, found.start() - 80):found.end() + 40]!r}"


def _formulas_are_well_formed_mathml(site):
    for name, page in pages(site).items():
        maths = re.findall(r"<math\b.*?</math>", page, flags=re.S)
        if name not in ("index.html",):
            assert maths, name
        for m in maths:
            ET.fromstring(_xml_entities(m))


def _offline_every_image_is_local_and_drawn(site):
    for name, page in pages(site).items():
        for attr in re.findall(r'(?:src|href)="([^"]+)"', page):
            assert not re.match(r"[a-z]+://", attr), (name, attr)
        for src in re.findall(r'<img src="([^"]+)"', page):
            path = site / src
            assert path.is_file() and ET.parse(path).getroot().tag.endswith("svg"), src
    assert {p.stem for p in (site / "figures").glob("*.svg")} >= {
        "fig2_friction_law", "fig4_phase_portrait", "ladder_errors", "law_cost_error", "ode_solvers",
        "stop_time_orders", "sphere_history"}


def _two_builds_write_the_same_bytes(site, tmp_path):
    """A second build of two steps, in a fresh interpreter with another hash seed, writes exactly
    the pages and figures of the first."""
    env = dict(os.environ, PYTHONHASHSEED="12345")
    steps = ("02_q_integrals", "07_similarity_reduction")
    proc = subprocess.run([sys.executable, "-m", "contensou_sym", "report", "--only", "0[27]_*",
                           "--out", str(tmp_path)], capture_output=True, text=True, env=env, timeout=900)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert sorted(p.stem for p in tmp_path.glob("0*.html")) == list(steps)
    for step in steps:
        assert (tmp_path / f"{step}.html").read_bytes() == (site / f"{step}.html").read_bytes(), step
    figures = list((tmp_path / "figures").glob("*.svg"))
    assert figures
    for fig in figures:
        assert fig.read_bytes() == (site / "figures" / fig.name).read_bytes(), fig.name


def test_a_failing_step_shows_its_traceback_and_fails_the_build(tmp_path, monkeypatch):
    bad = tmp_path / "01_broken.py"
    bad.write_text("# %% [markdown]\n# # Broken\n\n# %%\nraise RuntimeError('no such law')\n")
    monkeypatch.setattr(report, "scripts", lambda: [bad])
    monkeypatch.setattr(verify, "records", lambda stream=None: [])
    monkeypatch.setattr(paper, "errata", lambda *parts: [])
    out = tmp_path / "site"
    assert report.build(out, stream=io.StringIO()) == 1
    page = (out / "01_broken.html").read_text()
    assert "This step failed" in page and "no such law" in page
    assert report.build(out, only="no-such-step", stream=io.StringIO()) == 2


# --- the pieces ---

def _esc(s: str) -> str:
    return html.escape(s)


def _xml_entities(m: str) -> str:
    return m.replace("&InvisibleTimes;", "&#x2062;").replace("&ExponentialE;", "&#x2147;").replace(
        "&dd;", "&#x2146;").replace("&pi;", "&#x3c0;").replace("&ImaginaryI;", "&#x2148;")


def test_cells_are_the_percent_format_cells():
    src = "# %% [markdown]\n# # Title\n#\n# prose\n\n# %%\nx = 1\n\n# %%\n\n# %% [markdown]\n# end\n"
    assert report.cells(src) == [("markdown", "# Title\n\nprose"), ("code", "x = 1"), ("markdown", "end")]


def test_every_script_opens_with_a_titled_markdown_cell():
    for path in report.scripts():
        first = report.cells(path.read_text(encoding="utf-8"))[0]
        assert first[0] == "markdown" and first[1].startswith("# "), path.name


def test_scripts_open_as_notebooks_with_jupytext():
    jupytext = pytest.importorskip("jupytext", reason="jupytext is the optional extra 'notebook'")
    for path in report.scripts():
        text = path.read_text(encoding="utf-8")
        nb = jupytext.reads(text, fmt="py:percent")
        ours = report.cells(text)
        theirs = [(c.cell_type, c.source) for c in nb.cells if c.source.strip()]
        assert [k for k, _ in theirs] == [k for k, _ in ours], path.name


def test_markdown_prose():
    out = report.markdown("# T\na *b* `c`\n\n    J = 2/5 m R²\n\n- one\n- two")
    assert out == ("<h1>T</h1>\n<p>a <em>b</em> <code>c</code></p>\n<pre>J = 2/5 m R²</pre>\n"
                   "<ul><li>one</li><li>two</li></ul>")


def test_show_prints_text_outside_a_report_and_records_inside(capsys):
    import sympy as sp

    k = sp.Symbol("k")
    display.show("F =", 3 * sp.pi * k / 8)
    assert capsys.readouterr().out == "F = 3*pi*k/8\n"
    with display.recording() as items:
        display.show("F =", k)
        display.table(("a", "b"), [(1, k)])
    assert items == [("line", ("F =", k)), ("table", (("a", "b"), [(1, k)]))]


def test_display_errors_name_the_argument():
    with pytest.raises(ValueError, match="rows must have 2 cells"):
        display.table(("a", "b"), [(1,)])
    with pytest.raises(ValueError, match="name must be one of"):
        display.figure("fig3")
    with pytest.raises(ValueError, match="patterns"):
        display.verdicts()


def test_matches_globs_and_substrings():
    assert display.matches(["(1.3)"], "(1.3) k <= 1")
    assert display.matches(["tau*"], "tau*, (u, v)(tau)")
    assert not display.matches(["(1.3)*"], "M_h (1.3)")


def test_mathml_of_the_paper_notation():
    import sympy as sp

    from contensou_sym.symbols import k, theta_star

    pw = to_mathml(sp.Piecewise((k, k <= 1), (1 / k, True)))
    assert "<mtable" in pw and "otherwise" in pw and "piecewise" not in pw
    hy = to_mathml(sp.hyper([1, k], [2], -k))
    assert "<mmultiscripts>" in hy and "hyper" not in hy
    assert "<msup><mi>&#952;</mi><mi>*</mi></msup>" in to_mathml(theta_star)
    for m in (pw, hy, to_mathml(sp.RisingFactorial(sp.Rational(1, 2), k)), to_mathml(sp.O(k**3))):
        root = ET.fromstring(_xml_entities(m))
        assert root.tag == "{http://www.w3.org/1998/Math/MathML}math"


def test_a_script_run_alone_prints_plain_text():
    path = next(p for p in report.scripts() if p.name.startswith("01_"))
    proc = subprocess.run([sys.executable, str(path)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "Hertz pressure" in proc.stdout and RAW_TEX.search(proc.stdout) is None


# --- in a real browser ---

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")

PROBE = """<script>
window.addEventListener('load', () => {
  const r = e => e.getBoundingClientRect();
  const maths = [...document.querySelectorAll('math')];
  const fracs = [...document.querySelectorAll('mfrac')].filter(f => f.children.length === 2);
  const imgs = [...document.images];
  const out = {
    math: maths.length,
    empty_math: maths.filter(m => r(m).width <= 0 || r(m).height <= 0).length,
    fractions: fracs.length,
    flat_fractions: fracs.filter(f => r(f.children[0]).bottom > r(f.children[1]).top + 1).length,
    images: imgs.length,
    broken_images: imgs.filter(i => !(i.complete && i.naturalWidth > 0)).length,
    text: (() => { const b = document.body.cloneNode(true);
                   b.querySelectorAll('pre.code').forEach(e => e.remove()); return b.innerText; })(),
  };
  const pre = document.createElement('pre'); pre.id = 'probe';
  pre.textContent = JSON.stringify(out); document.body.appendChild(pre);
});
</script>"""


def _chromium(*args: str, cwd: Path) -> str:
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={cwd / 'profile'}", "--virtual-time-budget=15000"]
    proc = subprocess.run([CHROMIUM, *flags, *args], capture_output=True, text=True, timeout=180, cwd=cwd)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout


def _pages_lay_out_in_headless_chromium(site, name, tmp_path):
    probe = site / f"probe_{name}"
    probe.write_text(pages(site)[name].replace("</body>", PROBE + "</body>"), encoding="utf-8")
    dom = _chromium("--dump-dom", probe.as_uri(), cwd=tmp_path)
    found = json.loads(html.unescape(re.search(r'<pre id="probe">(.*?)</pre>', dom, re.S).group(1)))
    assert found["empty_math"] == 0 and found["flat_fractions"] == 0 and found["broken_images"] == 0
    assert RAW_TEX.search(found["text"]) is None
    if name != "index.html":
        assert found["math"] > 20 and found["fractions"] > 5
    if name == "05_pade.html":
        assert found["images"] >= 3
    shot = tmp_path / "shot.png"
    _chromium(f"--screenshot={shot}", "--window-size=1200,1600", (site / name).as_uri(), cwd=tmp_path)
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# --- the site: built once, in one worker, and every claim about it checked on that build ---

def test_the_report_site(tmp_path_factory):
    """The whole site: a page per step, coverage of equations and verdicts, no raw TeX, MathML,
    offline images, determinism, and (with Chromium) the layout in a real browser."""
    site = build_site(tmp_path_factory.mktemp("report") / "site")
    _a_page_per_step_an_index_and_errata(site)
    _every_equation_number_of_the_paper_is_cited(site)
    _every_printed_formula_is_shown_with_its_computed_verdict(site)
    _every_check_of_verify_is_shown_on_a_step_page(site)
    _errata_page_lists_every_correction(site)
    _no_raw_tex_is_visible(site)
    _formulas_are_well_formed_mathml(site)
    _offline_every_image_is_local_and_drawn(site)
    _two_builds_write_the_same_bytes(site, tmp_path_factory.mktemp("rebuild"))
    if CHROMIUM is None:
        pytest.skip("the layout check needs Chromium (Debian package 'chromium'; .ci/run installs it)")
    for name in ("index.html", "03_closed_forms.html", "05_pade.html"):
        _pages_lay_out_in_headless_chromium(site, name, tmp_path_factory.mktemp("chromium"))
