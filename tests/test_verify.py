"""`contensou-sym verify`: every registered check passes, and the runner reports failures."""

import json

import pytest

from contensou_sym import cli, verify

CHECKS = verify.load_checks()


@pytest.mark.parametrize("c", CHECKS, ids=[c.name for c in CHECKS])
def test_check_passes(c):
    for rec in verify.run_one(c):
        assert rec.status != "failed", f"{rec.subject}: {rec.detail}"


def test_a_raising_check_is_recorded_as_failed_and_the_run_exits_1(monkeypatch, capsys):
    def broken():
        raise ZeroDivisionError("on purpose")

    monkeypatch.setattr(verify, "REGISTRY", [verify.Check("broken on purpose", "(0.0)", broken)])
    monkeypatch.setattr(verify, "load_checks", lambda: verify.REGISTRY)
    assert verify.run() == 1
    out = capsys.readouterr().out
    assert "failed" in out and "ZeroDivisionError" in out


def test_only_and_json(tmp_path, capsys):
    path = tmp_path / "out.json"
    rc = cli.main(["verify", "--only", "transverse force", "--json", str(path)])
    assert rc == 0
    data = json.loads(path.read_text())
    assert data and all("transverse" in r["name"] for r in data)
    assert {"name", "equation", "status", "detail", "seconds"} <= set(data[0])


def test_only_with_no_match_is_an_error(capsys):
    assert cli.main(["verify", "--only", "no-such-check-xyz"]) == 2


def test_record_rejects_unknown_status():
    with pytest.raises(ValueError, match="status must be"):
        verify.Verdict("x", "(1.1)", "fine")


def test_help_lists_every_subcommand(capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main(["--help"])
    assert exc.value.code == 0
    out = capsys.readouterr().out
    for cmd in ("verify", "report", "regenerate", "bench", "simulate", "plot"):
        assert cmd in out
