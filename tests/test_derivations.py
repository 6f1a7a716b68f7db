"""The narrated derivation scripts run to the end and print LaTeX."""

from pathlib import Path

import pytest

from contensou_sym import report

FOLDER = Path(__file__).resolve().parent.parent / "derivations"
SCRIPTS = report.scripts(FOLDER)


def test_the_first_three_steps_exist():
    names = {p.name for p in SCRIPTS}
    assert {"01_hertz_contact.py", "02_q_integrals.py", "03_closed_forms.py"} <= names


@pytest.mark.parametrize("path", SCRIPTS, ids=[p.name for p in SCRIPTS])
def test_script_runs(path):
    rc, text, _ = report.run_script(path)
    assert rc == 0, text[-2000:]
    assert "\\" in text  # printed some LaTeX


def test_report_writes_a_page_per_script_and_an_index(tmp_path):
    (tmp_path / "derivations").mkdir()
    script = tmp_path / "derivations" / "02_q_integrals.py"
    script.write_text((FOLDER / "02_q_integrals.py").read_text())
    rc = report.run(out_dir=str(tmp_path / "derivations" / "report"))
    assert rc == 0
    page = (tmp_path / "derivations" / "report" / "02_q_integrals.md").read_text()
    assert "Q_1(\\theta, k)" in page
    assert "02_q_integrals" in (tmp_path / "derivations" / "report" / "index.md").read_text()


def test_a_failing_script_makes_the_report_fail(tmp_path):
    (tmp_path / "derivations").mkdir()
    (tmp_path / "derivations" / "01_broken.py").write_text("raise SystemExit(3)\n")
    assert report.run(out_dir=str(tmp_path / "derivations" / "report")) == 1
