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
import sympy

from contensou_sym import display, paper, report, verify
from contensou_sym.mathml import to_mathml
from contensou_sym.teach import latex, mathml, notation, pdf
from contensou_sym.verification.verdicts import Number, decode_note, encode_note, note, plain

EQUATIONS = [f"(1.{i})" for i in range(1, 7)] + [f"(2.{i})" for i in range(1, 9)]
# TeX that must never reach a reader: commands and braced scripts
RAW_TEX = re.compile(r"\\(frac|left|right|sqrt|operatorname|mathrm|cdot|quad|begin|end|dot|int|le|ge|"
                     r"approx|infty|tau|theta|mu|sigma|varepsilon|pi)\b|[\^_]\{|\$")
# SymPy's and Python's text forms that must never reach a reader outside the code cells
RAW_PYTHON = re.compile(r"\*\*|sqrt\(|\*pi|pi\*|Matrix\(|\[\(|\{'|immutable|\bTrue\b|\bFalse\b|\bNone\b|"
                        r"\bmoment_about_ic\b|:mod:|:func:")
CODE = ("code", "listing")


class _Text(html.parser.HTMLParser):
    """The text a reader sees as prose and formulas: all but <style> and the scripts' source
    code (<pre class="code">, Python, where ``Q_{n}`` is an f-string and not TeX)."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.parts, self._skip, self._stack = [], 0, []

    def handle_starttag(self, tag, attrs):
        if tag in ("meta", "img", "br", "hr", "link", "input"):
            return
        classes = dict(attrs).get("class", "") or ""
        skip = tag in ("style", "script") or (tag in ("pre", "details") and bool(set(classes.split()) & set(CODE)))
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


def build_site(out: Path, pdf: bool = False) -> Path:
    log = out.parent / f"{out.name}.log"
    with open(log, "w", encoding="utf-8") as fh:
        rc = report.build(out, stream=fh, pdf=pdf)
    assert rc == 0, log.read_text()
    return out


def pages(site: Path) -> dict[str, str]:
    return {p.name: p.read_text(encoding="utf-8") for p in sorted(site.glob("*.html"))
            if not p.name.startswith(("probe", "print"))}


STEP_PAGES = lambda site: {n: t for n, t in pages(site).items() if n not in ("index.html", "errata.html", "notation.html")}


def _a_page_per_step_an_index_and_errata(site):
    names = set(pages(site))
    assert {"index.html", "errata.html", "notation.html"} <= names
    assert {f"{p.stem}.html" for p in report.scripts()} <= names
    index = pages(site)["index.html"]
    for p in report.scripts():
        assert f'href="{p.stem}.html"' in index


def _every_equation_number_of_the_paper_is_cited(site):
    text = " ".join(visible_text(t) for t in STEP_PAGES(site).values())
    missing = [e for e in EQUATIONS if e not in text]
    assert not missing


def _every_printed_formula_is_shown_with_its_computed_verdict(site):
    steps = " ".join(STEP_PAGES(site).values())
    for e in paper.errata(*paper.parts()):
        shown = re.findall(rf'<tr[^>]*><td>{re.escape(report._subject(e.equation))}</td>.*?<span class="status (\w+)">', steps)
        assert shown and set(shown) == {e.status}, (e.equation, shown)
        assert report._rich(report._note(e)) in steps, e.equation


def _every_check_of_verify_is_shown_on_a_step_page(site):
    steps = " ".join(STEP_PAGES(site).values())
    errata = {f"printed {e.equation}" for e in paper.errata(*paper.parts())}
    missing = [r.subject for r in verify.records() if r.subject not in errata and
               f"<td>{report._subject(r.subject)}</td>" not in steps]
    assert not missing


def _errata_page_lists_every_correction(site):
    page = pages(site)["errata.html"]
    for e in paper.errata(*paper.parts()):
        if e.status != "confirmed":
            assert report._rich(report._note(e)) in page, e.equation


def _no_raw_tex_is_visible(site):
    for name, page in pages(site).items():
        found = RAW_TEX.search(visible_text(page))
        assert found is None, f"{name}: {visible_text(page)[max(0, found.start() - 80):found.end() + 40]!r}"


def _no_python_text_form_is_visible(site):
    for name, page in pages(site).items():
        text = visible_text(re.sub(r"<math\b.*?</math>", " ", page, flags=re.S))
        found = RAW_PYTHON.search(text)
        assert found is None, f"{name}: {text[max(0, found.start() - 80):found.end() + 40]!r}"


def _each_step_page_is_a_text(site):
    """A step opens with what it derives (its lead and what the checks found), then the derivation
    with the code folded, then the verdicts; at its foot, how to reproduce it."""
    for name, page in STEP_PAGES(site).items():
        body = page[page.index("<main>"):]
        lead, derivation = body.index('<div class="lead">'), body.index('<section class="derivation">')
        assert lead < derivation and "<h1>" in body[lead:derivation], name
        folded = re.findall(r'<details class="code"><summary>[^<]*</summary><pre class="code">', body)
        assert folded and len(folded) == body.count('<pre class="code">'), name
        if '<section class="checks">' in body:
            assert body.index('<section class="checks">') > derivation
            assert 'What the checks found:' in body[lead:derivation], name
        stem = name[:-5]
        assert f"contensou-sym report --only {stem}</code>" in page and verify.source_hash() in page, name


def _notation_lists_every_symbol(site):
    from contensou_sym.derive import symbols

    page = pages(site)["notation.html"]
    every = {v for v in vars(symbols).values() if isinstance(v, __import__("sympy").Symbol)}
    listed = {sym for sym, _, _ in notation.symbols()}
    assert every == listed
    assert page.count("<tr>") == len(notation.symbols()) + len(notation.PROOFS) + 2
    assert all(meaning for _, meaning, _ in notation.symbols()), [s for s, m, _ in notation.symbols() if not m]


def _formulas_tex_parses_and_covers_the_errata(site):
    text = (site / "formulas.tex").read_text(encoding="utf-8")
    envs = re.findall(r"\\begin\{equation\}(.*?)\\end\{equation\}", text, flags=re.S)
    assert envs and text.count("\\begin{equation}") == len(envs) == text.count("\\end{equation}")
    labels = []
    for env in envs:
        depth = 0
        for ch in re.sub(r"\\[{}]", "", env):
            depth += {"{": 1, "}": -1}.get(ch, 0)
            assert depth >= 0, env
        assert depth == 0, env
        found = re.findall(r"\\label\{([^}]*)\}", env)
        assert len(found) == 1, env
        labels += found
    assert len(set(labels)) == len(labels)
    errata = [e for e in paper.errata(*paper.parts()) if e.status != "confirmed"]
    assert errata
    for e in errata:
        assert latex.label(e.equation) in labels, e.equation
        assert f"% {e.equation}: {e.status}" in text
    for eq in ("1.4", "1.6"):  # the proved maximum errors of the fits
        for kind in ("rel", "abs"):
            assert f"zh:{eq}-max-{kind}-error" in labels
        assert text.count(f"% ({eq}) max error: proved") == 2


def _formulas_are_well_formed_mathml(site):
    for name, page in pages(site).items():
        maths = re.findall(r"<math\b.*?</math>", page, flags=re.S)
        if name not in ("index.html",):
            assert maths, name
        for m in maths:
            ET.fromstring(_xml_entities(m))


def _offline_every_image_is_local_and_drawn(site):
    for name, page in pages(site).items():
        for attr in re.findall(r'(?:src|href|url)[=(]"?([^")]+)"?', page):
            assert not re.match(r"[a-z]+://", attr), (name, attr)
        assert f"url(fonts/{report.FONT})" in page, name
        for src in re.findall(r'<img src="([^"]+)"', page):
            path = site / src
            assert path.is_file() and ET.parse(path).getroot().tag.endswith("svg"), src
    font = site / "fonts" / report.FONT
    packaged = Path(report.__file__).parent / "fonts"
    assert font.read_bytes() == (packaged / report.FONT).read_bytes() and font.read_bytes()[:4] == b"OTTO"
    assert "SIL OPEN FONT LICENSE Version 1.1" in (site / "fonts" / "OFL.txt").read_text(encoding="utf-8")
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
    for same in ("formulas.tex", "notation.html", f"fonts/{report.FONT}"):
        assert (tmp_path / same).read_bytes() == (site / same).read_bytes(), same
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


def test_formulas_in_text_are_mathml():
    m = mathml.formula("sigma(rho) = 3*N/(2*pi*eps**2)*sqrt(1 - rho**2/eps**2)")
    assert "<mi>σ</mi>" in m and "<msqrt>" in m and "<mfrac>" in m and m.count("<mo>=</mo>") == 1
    assert "<mi>F′</mi>" in mathml.formula("F'(0) = 3*pi/8")
    assert "<mo>≤</mo>" in mathml.formula("k <= 1") and "<mo>∼</mo>" in mathml.formula("M ~ 1/(5*k)")
    for src in ("x = 1", "k*M -> 1/5", "Integral(Q_2, (theta, 0, theta_star))", "0 < k < 1", "e > 0"):
        ET.fromstring(_xml_entities(mathml.formula(src)))
    html_ = report._text("a $k**2$ b")
    assert html_.startswith("a <math") and html_.endswith("</math> b") and "**" not in html_
    with pytest.raises(ValueError, match="unbalanced"):
        report._text("a $k")


def test_every_status_has_its_own_class_and_colour():
    from contensou_sym.verification.verdicts import STATUSES

    for status in STATUSES:
        assert report._status(status) == f'<span class="status {status}">{status}</span>'
        assert re.search(rf"\.{status}\{{color:#[0-9a-f]{{6}}\}}", report._CSS), status
    assert 'class="status other"' in report._status("pending")


def test_an_interval_as_written_is_bracketed():
    m = mathml.formula("[lo, hi]")
    assert "<mo>[</mo><mi>lo</mi><mo>,</mo><mi>hi</mi><mo>]</mo>" in m
    assert "<mo>(</mo><msub><mi>v</mi><mi>x</mi></msub><mo>,</mo>" in mathml.formula("(v_x, v_y)")
    ET.fromstring(_xml_entities(mathml.formula("lo <= max(abs(e)) <= hi")))


def test_dots_and_indices_in_the_paper_notation():
    assert '<mover accent="true"><mi>x</mi><mo>\u02d9</mo></mover>' in mathml.formula("xdot = v")
    assert '<mover accent="true"><mi>y</mi>' in mathml.formula("yddot")
    assert report._subject("(2.4) M_x, M_y") == "(2.4) M<sub>x</sub>, M<sub>y</sub>"
    assert report._subject("M_f = M_f^h - h F_f") == "M<sub>f</sub> = M<sub>f</sub><sup>h</sup> - h F<sub>f</sub>"
    assert report._subject("(1.2) q_pm; moment_about_ic") == "(1.2) q±; M<sub>h</sub>"


def test_a_negative_term_after_a_plus_is_written_with_a_minus():
    k = sympy.Symbol("k")
    shown = report._rich(("F = ", 3 * sympy.pi * k / 8, " + ", -3 * sympy.pi * k**3 / 32))
    assert "+" not in visible_text(shown) and "</math> − <math" in shown and shown.count("<mo>−</mo>") == 0


def test_numbers_have_fixed_digits_and_powers_of_ten():
    assert mathml.number(1.23456e-5) == ('<math xmlns="http://www.w3.org/1998/Math/MathML"><mrow><mn>1.23</mn>'
                                         '<mo>×</mo><msup><mn>10</mn><mrow><mo>−</mo><mn>5</mn></mrow></msup></mrow></math>')
    assert "<mn>0.5</mn>" in mathml.number(0.5) and "<mn>0.3333</mn>" in mathml.number(1 / 3, 4)
    assert "1.0e" not in report._scientific("err 1.0e-12") and "<msup>" in report._scientific("err 1.0e-12")
    assert "−" in mathml.to_mathml(__import__("sympy").Symbol("k") - 1)


def test_a_note_keeps_its_parts_through_json():
    import sympy as sp

    k = sp.Symbol("k", positive=True)
    parts = note("F(1) = ", 9 * sp.pi / 32, "; error ", 1.5e-17, " at ", Number(0.90591850045, 6), "")
    assert len(parts) == 6 and plain(parts) == "F(1) = 9*pi/32; error 1.5e-17 at 0.905919"
    back = decode_note(json.loads(json.dumps(encode_note(parts + (k**2,)))))
    assert back[1] == 9 * sp.pi / 32 and back[-1] == k**2 and back[-1].is_positive
    assert back[3] == Number(1.5e-17, 3) and back[5] == Number(0.90591850045, 6)


def test_proved_bounds_are_printed_rounded_outward():
    from fractions import Fraction

    lo, hi = Fraction(2, 3), Fraction(2, 3) + Fraction(1, 10**13)
    shown = latex.outward(lo, hi, 14)
    assert Fraction(shown[0]) <= lo and Fraction(shown[1]) >= hi and shown == ("0.66666666666666", "0.66666666666677")


def test_latex_labels_and_the_paper_notation():
    from contensou_sym.symbols import k, theta_star

    assert latex.label("(1.3) k <= 1") == "zh:1.3-k-le-1"
    assert latex.label("(2.7) 'elliptic right-hand side'") == "zh:2.7-prime-elliptic-right-hand-side-prime"
    assert latex.to_latex(theta_star / k) == r"\frac{\theta^{*}}{k}"


def test_notation_has_a_meaning_for_every_symbol():
    rows = notation.symbols()
    assert rows and all(m for _, m, _ in rows)
    assert any(str(s) == "alpha" and eq == "(2.2)" for s, _, eq in rows)


# --- in a real browser ---

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")

#: One page that holds every page of the site in an iframe of the given width (the site's files are
#: same-origin under --allow-file-access-from-files) and writes what it measured into <pre id=probe>.
PROBE = """<!DOCTYPE html><html><body>%s
<script>
const RAW = new RegExp(%s);
function probe(f) {
  const d = f.contentDocument, w = f.contentWindow, r = e => e.getBoundingClientRect();
  const b = d.body.cloneNode(true);
  b.querySelectorAll('pre.code, pre.listing, details.code').forEach(e => e.remove());
  const text = b.textContent, m = text.match(RAW);
  const braces = [...d.querySelectorAll('mo')].filter(o => o.textContent.trim() === '{'
      && o.nextElementSibling && o.nextElementSibling.localName === 'mtable');
  const fracs = [...d.querySelectorAll('mfrac')].filter(x => x.children.length === 2);
  const maths = [...d.querySelectorAll('math')];
  return {name: f.dataset.name,
          overflow: d.documentElement.scrollWidth - d.documentElement.clientWidth,
          raw: m ? text.slice(Math.max(0, m.index - 80), m.index + 40) : null,
          math: maths.length, empty_math: maths.filter(x => r(x).width <= 0 || r(x).height <= 0).length,
          fractions: fracs.length, flat_fractions: fracs.filter(x => r(x.children[0]).bottom > r(x.children[1]).top + 1).length,
          font: d.fonts.check('16px "STIX Math"') && [...d.fonts].some(x => x.family.includes('STIX') && x.status === 'loaded'),
          braces: braces.length,
          flat_braces: braces.filter(o => r(o).height < 1.5 * parseFloat(w.getComputedStyle(o).fontSize)).length,
          images: d.images.length, broken_images: [...d.images].filter(i => !(i.complete && i.naturalWidth > 0)).length};
}
window.addEventListener('load', () => setTimeout(() => {
  const pre = document.createElement('pre'); pre.id = 'probe';
  pre.textContent = JSON.stringify([...document.querySelectorAll('iframe')].map(probe));
  document.body.appendChild(pre);
}, 300));
</script></body></html>"""


def _chromium(*args: str, cwd: Path) -> str:
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={cwd / 'profile'}", "--virtual-time-budget=30000"]
    proc = subprocess.run([CHROMIUM, *flags, *args], capture_output=True, text=True, timeout=300, cwd=cwd)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout


def measured_in_chromium(site: Path, width: int, tmp: Path) -> dict[str, dict]:
    """What every page of the site measures in headless Chromium at a window ``width`` px wide."""
    frames = "".join(f'<iframe data-name="{n}" src="{n}" style="width:{width}px;height:900px;border:0"></iframe>'
                     for n in pages(site))
    probe = site / f"probe_{width}.html"
    probe.write_text(PROBE % (frames, json.dumps(RAW_PYTHON.pattern)), encoding="utf-8")
    dom = _chromium("--allow-file-access-from-files", f"--window-size={width + 40},900", "--dump-dom",
                    probe.as_uri(), cwd=tmp)
    probe.unlink()
    found = json.loads(html.unescape(re.search(r'<pre id="probe">(.*?)</pre>', dom, re.S).group(1)))
    return {f["name"]: f for f in found}


def _pages_lay_out_in_headless_chromium(site, tmp):
    """At 1280 and 800 px: no page overflows sideways, no Python or SymPy text form is visible, the
    math font is loaded, fractions are stacked and braces stretch, every image loads."""
    for width in (1280, 800):
        found = measured_in_chromium(site, width, tmp)
        assert set(found) == set(pages(site))
        for name, f in found.items():
            assert f["overflow"] <= 0, (width, name, f["overflow"])
            assert f["raw"] is None, (width, name, f["raw"])
            assert f["empty_math"] == 0 and f["flat_fractions"] == 0 and f["broken_images"] == 0, (width, name, f)
            assert f["flat_braces"] == 0, (width, name, f)
            if name != "index.html":
                assert f["math"] > 15 and f["font"], (width, name, f)
        assert found["03_closed_forms.html"]["braces"] >= 3 and found["errata.html"]["braces"] >= 1
        assert found["05_pade.html"]["images"] >= 3
    shot = tmp / "shot.png"
    _chromium(f"--screenshot={shot}", "--window-size=1280,1600", (site / "03_closed_forms.html").as_uri(), cwd=tmp)
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def _the_pdf_has_a_contents_page_and_every_step(site):
    target = site / "contensou-sym.pdf"
    data = target.read_bytes()
    assert data[:5] == b"%PDF-"
    assert re.findall(rb"/(?:CreationDate|ModDate) \(D:(\d{8})", data) == [b"19700101"] * 2  # undated: same bytes
    chapters = [f"ch-{p.stem}" for p in report.scripts()] + ["ch-errata", "ch-notation"]
    where = pdf.chapter_pages(target, ["ch-contents", *chapters])
    assert where.get("ch-contents") == 2, where
    starts = [where[c] for c in chapters]
    assert starts == sorted(starts) and len(set(starts)) == len(starts), where
    assert pdf.page_count(target) >= starts[-1] > len(chapters)
    printed = (site / "print.html").read_text(encoding="utf-8")
    for c in chapters:  # the contents page gives each chapter's page
        assert re.search(rf'href="#{c}">.*?</a></td><td class="pg">{where[c]}</td>', printed), c
    assert "@bottom-center{content:counter(page)" in printed


# --- the site: built once, in one worker, and every claim about it checked on that build ---

def test_the_report_site(tmp_path_factory):
    """The whole site: a page per step, coverage of equations and verdicts, no raw TeX or Python
    text, MathML, the pages as a text, the notation, formulas.tex, offline images and font,
    determinism, and (with Chromium) the layout in a real browser and the PDF."""
    site = build_site(tmp_path_factory.mktemp("report") / "site", pdf=CHROMIUM is not None)
    _a_page_per_step_an_index_and_errata(site)
    _every_equation_number_of_the_paper_is_cited(site)
    _every_printed_formula_is_shown_with_its_computed_verdict(site)
    _every_check_of_verify_is_shown_on_a_step_page(site)
    _errata_page_lists_every_correction(site)
    _no_raw_tex_is_visible(site)
    _no_python_text_form_is_visible(site)
    _each_step_page_is_a_text(site)
    _notation_lists_every_symbol(site)
    _formulas_tex_parses_and_covers_the_errata(site)
    _formulas_are_well_formed_mathml(site)
    _offline_every_image_is_local_and_drawn(site)
    _two_builds_write_the_same_bytes(site, tmp_path_factory.mktemp("rebuild"))
    if CHROMIUM is None:
        pytest.skip("the layout check and the PDF need Chromium (Debian package 'chromium'; .ci/run installs it)")
    _pages_lay_out_in_headless_chromium(site, tmp_path_factory.mktemp("chromium"))
    _the_pdf_has_a_contents_page_and_every_step(site)
