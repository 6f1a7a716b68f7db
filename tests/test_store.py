"""The derivation store: written by the command line only, read by everyone, never trusted blindly."""

import os
import subprocess
import sys

import pytest
import sympy as sp

from contensou_sym import contact, store
from contensou_sym.symbols import k, theta

CALLS = []


@store.stored
def _square(n: int) -> int:
    CALLS.append(n)
    return n * n


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("CONTENSOU_SYM_CACHE", str(tmp_path))
    monkeypatch.delenv("CONTENSOU_SYM_STORE", raising=False)
    _square.cache_clear()
    CALLS.clear()
    return tmp_path


def _entries(folder):
    return sorted(folder.rglob("*.pickle"))


def _write_as_the_command_line(monkeypatch, n):
    """What a command-line run does: writing enabled, outside a test."""
    monkeypatch.setenv("CONTENSOU_SYM_STORE_WRITE", "1")
    monkeypatch.delenv("PYTEST_CURRENT_TEST")
    try:
        return _square(n)
    finally:
        monkeypatch.setenv("PYTEST_CURRENT_TEST", "test_store")


def test_a_test_never_writes_even_with_writing_enabled(cache, monkeypatch):
    monkeypatch.setenv("CONTENSOU_SYM_STORE_WRITE", "1")
    assert not store.writable()
    assert _square(3) == 9 and _entries(cache) == []


def test_an_entry_written_by_the_command_line_is_read_back(cache, monkeypatch):
    assert _write_as_the_command_line(monkeypatch, 4) == 16 and len(_entries(cache)) == 1
    _square.cache_clear()
    assert _square(4) == 16 and CALLS == [4]        # read from disk, not recomputed
    assert _entries(cache)[0].parent.name.startswith(f"derivations-{store.source_hash()}-")


def test_a_corrupt_entry_is_ignored_and_rebuilt(cache, monkeypatch):
    _write_as_the_command_line(monkeypatch, 5)
    (entry,) = _entries(cache)
    blob = bytearray(entry.read_bytes())
    blob[-3] ^= 0xFF                                 # one byte of the payload flipped
    entry.write_bytes(bytes(blob))
    _square.cache_clear()
    assert _square(5) == 25 and CALLS == [5, 5]      # recomputed: the checksum failed
    _square.cache_clear()
    _write_as_the_command_line(monkeypatch, 5)       # a writer replaces it ...
    _square.cache_clear()
    assert _square(5) == 25 and CALLS == [5, 5, 5]   # ... and it is read again
    entry.write_bytes(b"not an entry")
    _square.cache_clear()
    assert _square(5) == 25 and CALLS == [5, 5, 5, 5]


def test_a_foreign_entry_is_ignored(cache, monkeypatch):
    _write_as_the_command_line(monkeypatch, 6)
    _write_as_the_command_line(monkeypatch, 7)
    six, seven = (store._path(f"{__name__}._square({n},)[]") for n in (6, 7))
    seven.write_bytes(six.read_bytes())              # a valid entry, but another key's
    _square.cache_clear()
    CALLS.clear()
    assert _square(7) == 49 and CALLS == [7]


def test_off_means_neither_read_nor_written(cache, monkeypatch):
    _write_as_the_command_line(monkeypatch, 8)
    monkeypatch.setenv("CONTENSOU_SYM_STORE", "off")
    _square.cache_clear()
    assert _square(8) == 64 and CALLS == [8, 8]


def test_a_derivation_written_by_a_command_line_process_is_the_derivation(cache):
    env = {key: value for key, value in os.environ.items() if key != "PYTEST_CURRENT_TEST"}
    code = ("from contensou_sym import contact, store; store.enable_writing(); "
            "contact.Q(1); contact.Q(2, 'uniform')")
    subprocess.run([sys.executable, "-c", code], env=env, check=True, timeout=600)
    assert len(_entries(cache)) == 2
    a = sp.sqrt(1 - k**2 * sp.sin(theta) ** 2)      # the closed forms of (1.2), independently
    expected = {(1, "hertz"): sp.pi / 2 * k * sp.cos(theta) * a**2,
                (2, "uniform"): 2 * a**3 / 3 + 2 * a * k**2 * sp.cos(theta) ** 2}
    for (n, pressure), value in expected.items():
        found, got = store._read(f"{contact.__name__}._Q({n}, {pressure!r})[]")
        assert found and sp.simplify(got - value) == 0
