"""`contensou-sym verify`: every registered check passes, and the runner reports failures."""

import json

import pytest

from contensou_sym import cli, verify

CHECKS = verify.load_checks()
CACHED = verify.cached_by_check()


@pytest.mark.parametrize("c", CHECKS, ids=[c.name for c in CHECKS])
def test_check_passes(c):
    """Every check passes.  When ``contensou-sym verify`` has run every check on this very
    source (its records cached under the source hash, :func:`verify.cached_by_check`), that run's
    records are the verdict; otherwise the check runs here."""
    records = CACHED[c.name] if CACHED is not None else verify.run_one(c)
    assert records
    for rec in records:
        assert rec.status != "failed", f"{rec.subject}: {rec.detail}"


def test_the_cache_holds_only_a_run_of_the_registered_checks(tmp_path, monkeypatch):
    monkeypatch.setenv("CONTENSOU_SYM_CACHE", str(tmp_path))
    assert verify.cached_by_check() is None
    fake = verify.Verdict("two plus two", "(0.1)", "confirmed", "4")
    verify._write_cache({"a check that is not registered": [fake]})
    assert verify.cached_by_check() is None and verify.cached_records() is None
    verify._write_cache({c.name: [fake] for c in CHECKS})
    assert verify.cached_records() == [fake] * len(CHECKS)
    assert verify.cache_path().parent == tmp_path and verify.source_hash() in verify.cache_path().name


def test_a_run_of_a_test_registry_does_not_touch_the_cache(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("CONTENSOU_SYM_CACHE", str(tmp_path))
    monkeypatch.setattr(verify, "REGISTRY", [verify.Check("fine", "(0.0)", lambda: ("confirmed", ""))])
    monkeypatch.setattr(verify, "load_checks", lambda: verify.REGISTRY)
    assert verify.run() == 0
    assert not list(tmp_path.iterdir())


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
