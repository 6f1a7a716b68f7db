"""The registry of checks run by ``contensou-sym verify``.

A check is a small function in one of the modules of :mod:`contensou_sym.verification.checks` (one module per
part of the paper), registered with :func:`check`, that returns a :class:`Verdict`
(or a ``(status, detail)`` pair that :func:`run` turns into one).  Status is one of

* ``"confirmed"``  the paper's claim (or the package's own claim) holds exactly;
* ``"corrected"``  the check passed, but what holds differs from what the paper prints;
* ``"reconstructed"`` the printed (OCR) text is unreadable; the reading given is confirmed;
* ``"proved"``     a ball of interval arithmetic encloses the claimed value (computed and tight,
  :mod:`contensou_sym.proofs`): a theorem, where ``confirmed`` may rest on sampling;
* ``"failed"``     the claim does not hold: ``contensou-sym verify`` exits 1.

Checks raise nothing on purpose; an exception inside a check is recorded as ``failed`` with the
traceback's last line, so one broken derivation does not hide the others.  The tests call the
same checks (``tests/test_verify.py``).

A run of every check leaves its records in the user's cache (:func:`cache_path`, keyed by a hash
of the package's source), where ``contensou-sym report`` finds them instead of running the
checks again; :func:`records` gives the cached records while they are current, else runs the
checks.
"""

from __future__ import annotations

import fnmatch
import json
import os
import re
import sys
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable

from ..base.store import cache_dir, source_hash
from .verdicts import STATUSES, Verdict, decode_note, encode_note, plain


#: What ``contensou-sym verify --json PATH`` writes (JSON Schema, draft 2020-12): one record per
#: checked equation, in the order of the table.  ``tests/test_cli.py`` validates real output.
JSON_SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "contensou-sym verify --json",
    "description": "The records of the checks run, one per checked equation (Verdict).",
    "type": "array",
    "minItems": 1,
    "items": {
        "type": "object",
        "required": ["name", "equation", "status", "detail", "seconds"],
        "additionalProperties": False,
        "properties": {
            "name": {"type": "string", "minLength": 1, "description": "the check"},
            "equation": {"type": "string", "description": "the paper's equation it checks, e.g. (1.3)"},
            "status": {"enum": list(STATUSES), "description": "failed makes verify exit 1"},
            "detail": {"type": "string", "description": "what was found"},
            "seconds": {"type": "number", "minimum": 0, "description": "run time of the check (per record)"},
        },
    },
}


@dataclass
class Check:
    """A registered check; an ``alone`` check (a long one that shares no work with the others)
    runs in a process of its own, beside the others, when the machine has more than one core.

    >>> c = Check("F at 0", "(1.3)", lambda: ("confirmed", "F(0) = 0"))
    >>> run_one(c)[0].status
    'confirmed'
    """

    name: str
    equation: str
    func: Callable[[], tuple[str, str]]
    section: str = field(default="")
    alone: bool = False


REGISTRY: list[Check] = []


def check(name: str, equation: str, section: str = "", alone: bool = False) -> Callable:
    """Register ``func() -> (status, detail)`` as the check ``name`` of paper equation ``equation``.

    >>> from unittest import mock
    >>> with mock.patch("contensou_sym.verification.verify.REGISTRY", []) as registry:  # (not the real one)
    ...     @check("F at 0", "(1.3)", section="1")
    ...     def f_at_zero():
    ...         return passed(True, "F(0) = 0")
    ...     [(c.name, c.equation, c.func()) for c in registry]
    [('F at 0', '(1.3)', ('confirmed', 'F(0) = 0'))]
    """

    def register(func: Callable[[], tuple[str, str]]) -> Callable[[], tuple[str, str]]:
        if any(c.name == name for c in REGISTRY):
            raise ValueError(f"duplicate check name {name!r}")
        REGISTRY.append(Check(name, equation, func, section, alone))
        return func

    return register


def passed(condition: bool, detail: str, *, printed_differs: bool = False) -> tuple[str, str]:
    """(status, detail): confirmed/corrected when ``condition`` holds, failed otherwise.

    >>> passed(True, "as printed"), passed(True, "sign", printed_differs=True), passed(False, "off by 2")
    (('confirmed', 'as printed'), ('corrected', 'sign'), ('failed', 'off by 2'))
    """
    if not condition:
        return "failed", detail
    return ("corrected" if printed_differs else "confirmed"), detail


def run_one(c: Check) -> list[Verdict]:
    """Run one check, timing it and turning an exception into a failed record.

    A check returns ``(status, detail)``, or a list of ``(name, equation, status, detail)`` when
    it checks several equations at once (e.g. every printed formula of a section).

    >>> broken = Check("broken", "(1.3)", lambda: 1 / 0)
    >>> r = run_one(broken)[0]
    >>> r.status, r.detail
    ('failed', 'raised ZeroDivisionError: division by zero')
    """
    t0 = time.perf_counter()
    try:
        out = c.func()
        rows = [(c.name, c.equation, *out)] if isinstance(out, tuple) else list(out)
        if not rows:
            rows = [(c.name, c.equation, "failed", "the check returned no result")]
    except Exception as exc:  # noqa: BLE001 - a check must not take the others down
        last = traceback.format_exception_only(type(exc), exc)[-1].strip()
        rows = [(c.name, c.equation, "failed", f"raised {last}")]
    dt = (time.perf_counter() - t0) / len(rows)
    return [record(name, eq, status, detail, seconds=dt) for name, eq, status, detail in rows]


def record(name: str, equation: str, status: str, detail, **fields) -> Verdict:
    """The Verdict of a check: ``detail`` is plain text or a note (:func:`.verdicts.note`), kept
    as the record's ``note`` with its plain text as ``detail``.

    >>> import sympy as sp
    >>> r = record("F at 0", "(1.3)", "confirmed", ("F(0) = ", sp.Integer(0)))
    >>> r.detail, r.note
    ('F(0) = 0', ('F(0) = ', 0))
    """
    parts = (detail,) if isinstance(detail, str) else tuple(detail)
    return Verdict(name, equation, status, plain(parts), note=parts, **fields)


def _run_named(name: str) -> list[Verdict]:
    """Run the registered check ``name`` (in a worker process)."""
    return run_one(next(c for c in load_checks() if c.name == name))


def _start_alone(chosen: list[Check]) -> dict:
    """Futures of the ``alone`` checks, each started in its own process (none on one core)."""
    alone = [c for c in chosen if c.alone]
    if not alone or (os.cpu_count() or 1) < 2:
        return {}
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    try:
        pool = ProcessPoolExecutor(max_workers=len(alone), mp_context=multiprocessing.get_context("spawn"))
        futures = {c.name: pool.submit(_run_named, c.name) for c in alone}
    except OSError:
        return {}
    pool.shutdown(wait=False)
    return futures


def load_checks() -> list[Check]:
    """Import the modules whose checks are registered here and return the registry, in the order
    of the paper (module by module, each in the order of its source), whichever was imported first.

    >>> checks = load_checks()
    >>> all(isinstance(c, Check) for c in checks), {"(1.3)", "(1.5)"} <= {c.equation for c in checks}
    (True, True)
    """
    import importlib
    import pkgutil

    from . import checks

    for mod in sorted(m.name for m in pkgutil.iter_modules(checks.__path__)):
        importlib.import_module(f"{checks.__name__}.{mod}")  # registers its checks
    REGISTRY.sort(key=lambda c: (c.func.__module__, c.func.__code__.co_firstlineno))
    return REGISTRY


def select(checks: Iterable[Check], pattern: str | None) -> list[Check]:
    """Checks whose name or equation matches the glob ``pattern`` (substring if no wildcard).

    >>> checks = [Check("F at 0", "(1.3)", lambda: ("confirmed", "")), Check("M at 0", "(1.5)", lambda: ("confirmed", ""))]
    >>> [c.name for c in select(checks, "1.5")], [c.name for c in select(checks, "F*")]
    (['M at 0'], ['F at 0'])
    """
    checks = list(checks)
    if not pattern:
        return checks
    if not any(ch in pattern for ch in "*?["):
        pattern = f"*{pattern}*"
    return [c for c in checks if fnmatch.fnmatch(c.name, pattern) or fnmatch.fnmatch(c.equation, pattern)]


def run(pattern: str | None = None, json_path: str | None = None, stream=None, cache: bool = False) -> int:
    """Run the selected checks with live progress, print the table, return the exit code; with
    ``cache`` a run of every check leaves its records in :func:`cache_path`.

    >>> import io
    >>> from unittest import mock
    >>> demo = [Check("F at 0", "(1.3)", lambda: ("confirmed", "F(0) = 0")),
    ...         Check("M at 0", "(1.5)", lambda: passed(True, "M(0) = 3π/16", printed_differs=True))]
    >>> out = io.StringIO()
    >>> with mock.patch("contensou_sym.verification.verify.load_checks", return_value=demo):
    ...     run(stream=out)                      # the exit code: no check failed
    0
    >>> print(out.getvalue().splitlines()[-1])
    confirmed: 1  corrected: 1  reconstructed: 0  proved: 0  failed: 0
    """
    stream = sys.stdout if stream is None else stream
    t_start = time.perf_counter()
    chosen = select(load_checks(), pattern)
    if not chosen:
        print(f"no check matches {pattern!r}", file=stream)
        return 2
    by_check: dict[str, list[Verdict]] = {}
    n = len(chosen)
    live = getattr(stream, "isatty", lambda: False)()
    futures = _start_alone(chosen)
    order = [c for c in chosen if c.name not in futures] + [c for c in chosen if c.name in futures]
    for c in order:
        i = chosen.index(c) + 1
        if live:
            print(f"[{i:>2}/{n}] {c.name:<44s} ...", end="", file=stream, flush=True)
        if c.name in futures:
            try:
                recs = futures[c.name].result()
            except Exception:  # noqa: BLE001 - the worker died: run the check here instead
                recs = run_one(c)
        else:
            recs = run_one(c)
        by_check[c.name] = recs
        elapsed = time.perf_counter() - t_start
        worst = "failed" if any(r.status == "failed" for r in recs) else recs[0].status
        label = worst if len(recs) == 1 else f"{worst} ({len(recs)} records)"
        seconds = sum(r.seconds for r in recs)
        print(f"{chr(13) if live else ''}[{i:>2}/{n}] {c.name:<44s} {label:<13s} {seconds:6.2f} s  (total {elapsed:6.1f} s)",
              file=stream, flush=True)
    records = [r for c in chosen for r in by_check[c.name]]
    print(file=stream)
    print(format_table(records), file=stream)
    total = time.perf_counter() - t_start
    slow = sorted(records, key=lambda r: -r.seconds)[:3]
    print(f"\n{len(records)} checks in {total:.1f} s; slowest: "
          + ", ".join(f"{r.subject} {r.seconds:.1f} s" for r in slow), file=stream)
    counts = {s: sum(r.status == s for r in records) for s in STATUSES}
    print("  ".join(f"{s}: {counts[s]}" for s in STATUSES), file=stream)
    note = proof_summary(records)
    if note:
        print(note, file=stream)
    if json_path:
        with open(json_path, "w", encoding="utf-8") as fh:
            json.dump(_as_json(records), fh, indent=2)
    if cache and pattern is None:
        _write_cache(by_check)
    return 1 if counts["failed"] else 0


_PROOF_NOTE = re.compile(r"relative width ([0-9.e+-]+); ([0-9]+) ball evaluations in ([0-9.]+) s")


def proof_summary(records: list[Verdict]) -> str:
    """The closing note on the ``proved`` records: how many, their relative widths, the cost (ball
    evaluations, and the seconds the proofs took where they were made: a run that reads them from
    the derivation store takes less), from the tail every proof's detail ends with.

    >>> r = Verdict("max |e| of (1.4)", "(1.4)", "proved",
    ...             "[0.3914, 0.3915]; relative width 2.0e-10; 812 ball evaluations in 3.5 s")
    >>> proof_summary([r])
    'proved: 1 enclosures by ball arithmetic, relative widths 2.0e-10 to 2.0e-10; cost 812 ball evaluations, 3.5 s of proof'
    >>> proof_summary([])
    ''
    """
    proved = [(r, _PROOF_NOTE.search(r.detail)) for r in records if r.status == "proved"]
    found = [(r, m) for r, m in proved if m]
    if not found:
        return ""
    widths = [float(m.group(1)) for _, m in found]
    cost = sum(int(m.group(2)) for _, m in found)
    seconds = sum(float(m.group(3)) for _, m in found)
    return (f"proved: {len(found)} enclosures by ball arithmetic, relative widths {min(widths):.1e} to "
            f"{max(widths):.1e}; cost {cost} ball evaluations, {seconds:.1f} s of proof")


def _as_json(records: list[Verdict]) -> list[dict]:
    return [{"name": r.subject, "equation": r.equation, "status": r.status, "detail": r.detail,
             "seconds": r.seconds} for r in records]


def cache_path() -> Path:
    """Where a full run leaves its records: one file per source hash (:func:`.store.source_hash`)
    in the cache directory that the derivation store shares (:func:`.store.cache_dir`).

    >>> cache_path().name == f"verify-{source_hash()}.json"
    True
    """
    return cache_dir() / f"verify-{source_hash()}.json"


def _write_cache(by_check: dict[str, list[Verdict]]) -> None:
    path = cache_path()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        body = {"checks": {name: [dict(row, note=encode_note(r.note)) for row, r in zip(_as_json(recs), recs)]
                           for name, recs in by_check.items()}}
        tmp.write_text(json.dumps(body, indent=1), encoding="utf-8")
        tmp.replace(path)
    except OSError:  # a read-only home: the report will run the checks itself
        pass


def cached_by_check() -> dict[str, list[Verdict]] | None:
    """The records of the last full run for this source, check by check (in that run's order), or
    None (also when that run did not run exactly the registered checks).

    >>> import tempfile
    >>> from unittest import mock
    >>> demo = [Check("F at 0", "(1.3)", lambda: ("confirmed", "F(0) = 0"))]
    >>> import io
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     with mock.patch("contensou_sym.verification.verify.cache_path", return_value=Path(folder) / "v.json"):
    ...         with mock.patch("contensou_sym.verification.verify.load_checks", return_value=demo):
    ...             before = cached_by_check()
    ...             _ = records(stream=io.StringIO())      # runs the checks and caches their records
    ...             after = cached_by_check()
    >>> before, list(after), after["F at 0"][0].status
    (None, ['F at 0'], 'confirmed')
    """
    try:
        body = json.loads(cache_path().read_text(encoding="utf-8"))
        if sorted(body["checks"]) != sorted(c.name for c in load_checks()):
            return None
        return {name: [Verdict(r["name"], r["equation"], r["status"], r["detail"], seconds=r["seconds"],
                               note=decode_note(r["note"])) for r in rows]
                for name, rows in body["checks"].items()}
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None


def cached_records() -> list[Verdict] | None:
    """The records of the last full run for this source, in order, or None.

    >>> import tempfile
    >>> from unittest import mock
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     with mock.patch("contensou_sym.verification.verify.cache_path", return_value=Path(folder) / "v.json"):
    ...         cached_records()                 # no run cached for this source: None
    """
    by_check = cached_by_check()
    return None if by_check is None else [r for recs in by_check.values() for r in recs]


def records(stream=None) -> list[Verdict]:
    """The records of every check: cached while current, else run (with progress on ``stream``)
    and cached.

    >>> import io, tempfile
    >>> from unittest import mock
    >>> demo = [Check("F at 0", "(1.3)", lambda: ("confirmed", "F(0) = 0"))]
    >>> progress = io.StringIO()
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     with mock.patch("contensou_sym.verification.verify.cache_path", return_value=Path(folder) / "v.json"):
    ...         with mock.patch("contensou_sym.verification.verify.load_checks", return_value=demo):
    ...             [(r.subject, r.status) for r in records(stream=progress)]
    [('F at 0', 'confirmed')]
    >>> print(progress.getvalue().strip())
    [verify 1/1] F at 0
    """
    cached = cached_records()
    if cached is not None:
        return cached
    stream = sys.stderr if stream is None else stream
    chosen = load_checks()
    by_check: dict[str, list[Verdict]] = {}
    for i, c in enumerate(chosen, 1):
        print(f"[verify {i}/{len(chosen)}] {c.name}", file=stream, flush=True)
        by_check[c.name] = run_one(c)
    _write_cache(by_check)
    return [r for recs in by_check.values() for r in recs]


def format_table(records: list[Verdict]) -> str:
    """A plain-text table: equation, check, status, seconds, detail.

    >>> print(format_table([Verdict("F at 0", "(1.3)", "confirmed", "F(0) = 0", seconds=0.25)]))
    equation  check   status     s     detail
    --------  ------  ---------  ----  ------
    (1.3)     F at 0  confirmed  0.25  F(0) = 0
    """
    rows = [("equation", "check", "status", "s", "detail")]
    rows += [(r.equation, r.subject, r.status, f"{r.seconds:.2f}", r.detail) for r in records]
    w = [max(len(row[i]) for row in rows) for i in range(4)]
    lines = []
    for j, row in enumerate(rows):
        lines.append("  ".join(row[i].ljust(w[i]) for i in range(4)) + "  " + row[4])
        if j == 0:
            lines.append("  ".join("-" * w[i] for i in range(4)) + "  " + "-" * 6)
    return "\n".join(lines)
