"""The derivation store: SymPy derivations kept on disk under a hash of the source that made them.

A derivation (the Hertz law, its series, the stable forms, the small-μ coefficients …) is a pure
function of the package's source and of the SymPy and mpmath that ran it.  :func:`stored` memoizes
such a function in memory and in the user's cache directory (:func:`cache_dir`:
``$CONTENSOU_SYM_CACHE``, else ``$XDG_CACHE_HOME/contensou-sym``, else ``~/.cache/contensou-sym``),
in a folder named for :func:`source_hash` and the versions of Python, SymPy, mpmath and NumPy, so
that ``contensou-sym verify``, ``regenerate``, ``report`` and the test workers derive each result
once per source.

* **Who writes.**  Only a command-line run (:func:`enable_writing`, called by the
  ``contensou-sym`` entry point and inherited by its worker processes), and never inside a test
  (``PYTEST_CURRENT_TEST`` set): a test that monkeypatches a derivation's inputs cannot leave its
  result behind.  Everyone reads.
* **What is trusted.**  An entry is a header (a magic line, the SHA-256 of the payload) and a
  pickle of ``(key, value)``; an entry whose header, checksum or key does not match, or that does
  not unpickle, is ignored (and rebuilt by a writer).  The checksum guards against corruption, not
  against someone who can write to your cache directory.
* ``CONTENSOU_SYM_STORE=off`` turns the store off (neither read nor written), for a run that must
  derive everything afresh.
"""

from __future__ import annotations

import functools
import hashlib
import os
import pickle
import shutil
import sys
from pathlib import Path
from typing import Any, Callable, TypeVar

__all__ = ["stored", "cache_dir", "source_hash", "store_dir", "enable_writing", "writable", "enabled",
           "PRESENTATION"]

T = TypeVar("T")

PACKAGE_DIR = Path(__file__).resolve().parents[1]
_MAGIC = b"contensou-sym derivation store 1\n"
_WRITE_FLAG = "CONTENSOU_SYM_STORE_WRITE"
#: how many source versions' folders a writer keeps (the newest by modification time)
KEEP = 4

#: Modules that present results and are never imported by a derivation or a check: not hashed.
PRESENTATION = ("cli.py", "teach/")


def cache_dir() -> Path:
    """``$CONTENSOU_SYM_CACHE``, else ``$XDG_CACHE_HOME/contensou-sym``, else ``~/.cache/contensou-sym``.

    >>> from unittest import mock
    >>> with mock.patch.dict(os.environ, {"CONTENSOU_SYM_CACHE": "/tmp/cs"}):
    ...     print(cache_dir().as_posix())
    /tmp/cs
    """
    base = os.environ.get("CONTENSOU_SYM_CACHE")
    if base:
        return Path(base)
    xdg = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(xdg) / "contensou-sym"


@functools.lru_cache(maxsize=1)
def source_hash() -> str:
    """SHA-256 (first 16 hex digits) of the package's ``.py`` files, all but :data:`PRESENTATION`.

    >>> h = source_hash()
    >>> len(h), set(h) <= set("0123456789abcdef")
    (16, True)
    """
    digest = hashlib.sha256()
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        rel = path.relative_to(PACKAGE_DIR).as_posix()
        if rel.startswith(PRESENTATION):
            continue
        digest.update(rel.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def _versions() -> str:
    import mpmath
    import numpy
    import sympy

    return f"py{sys.version_info[0]}.{sys.version_info[1]}-sympy{sympy.__version__}-mpmath{mpmath.__version__}" \
           f"-numpy{numpy.__version__}"


def store_dir() -> Path:
    """The folder of this source and these versions.

    >>> store_dir().name.startswith(f"derivations-{source_hash()}-py")
    True
    """
    return cache_dir() / f"derivations-{source_hash()}-{_versions()}"


def enabled() -> bool:
    """False when ``CONTENSOU_SYM_STORE`` is ``off``, ``0`` or ``no``: the store is neither read nor written.

    >>> from unittest import mock
    >>> with mock.patch.dict(os.environ, {"CONTENSOU_SYM_STORE": "off"}):
    ...     enabled()
    False
    """
    return os.environ.get("CONTENSOU_SYM_STORE", "").lower() not in ("off", "0", "no")


def enable_writing() -> None:
    """Let this process and the processes it starts write the store (the command line does this).

    >>> from unittest import mock
    >>> with mock.patch.dict(os.environ):
    ...     enable_writing()
    ...     os.environ["CONTENSOU_SYM_STORE_WRITE"]
    '1'
    """
    os.environ[_WRITE_FLAG] = "1"


def writable() -> bool:
    """True in a command-line run outside a test.

    >>> from unittest import mock
    >>> outside_tests = {k: v for k, v in os.environ.items() if k not in ("PYTEST_CURRENT_TEST", "CONTENSOU_SYM_STORE")}
    >>> with mock.patch.dict(os.environ, outside_tests, clear=True):
    ...     enable_writing()
    ...     print(writable())
    ...     os.environ["PYTEST_CURRENT_TEST"] = "a test"
    ...     print(writable())
    True
    False
    """
    return enabled() and os.environ.get(_WRITE_FLAG) == "1" and "PYTEST_CURRENT_TEST" not in os.environ


def _path(key: str) -> Path:
    return store_dir() / (hashlib.sha256(key.encode()).hexdigest()[:32] + ".pickle")


def _read(key: str) -> tuple[bool, Any]:
    """(found, value) of the entry for ``key``; (False, None) for a missing, corrupt or foreign entry."""
    try:
        blob = _path(key).read_bytes()
        head, digest, payload = blob[:len(_MAGIC)], blob[len(_MAGIC):len(_MAGIC) + 64], blob[len(_MAGIC) + 65:]
        if head != _MAGIC or digest.decode("ascii") != hashlib.sha256(payload).hexdigest():
            return False, None
        found_key, value = pickle.loads(payload)
        return (True, value) if found_key == key else (False, None)
    except Exception:  # noqa: BLE001 - any unreadable entry is no entry
        return False, None


def _write(key: str, value: Any) -> None:
    folder = store_dir()
    try:
        payload = pickle.dumps((key, value), protocol=4)
        fresh = not folder.exists()
        folder.mkdir(parents=True, exist_ok=True)
        if fresh:
            _prune(folder)
        tmp = _path(key).with_suffix(f".{os.getpid()}.tmp")
        tmp.write_bytes(_MAGIC + hashlib.sha256(payload).hexdigest().encode("ascii") + b"\n" + payload)
        tmp.replace(_path(key))
    except Exception:  # noqa: BLE001 - a read-only or full disk, an unpicklable value: not stored
        pass


def _prune(keep: Path) -> None:
    """Remove all but the KEEP newest folders of other source versions."""
    folders = sorted((p for p in keep.parent.glob("derivations-*") if p.is_dir() and p != keep),
                     key=lambda p: p.stat().st_mtime, reverse=True)
    for old in folders[KEEP - 1:]:
        shutil.rmtree(old, ignore_errors=True)


def stored(func: Callable[..., T]) -> Callable[..., T]:
    """Memoize ``func`` (a pure derivation of hashable, ``repr``-stable arguments) in memory and in
    the derivation store; a drop-in for ``functools.lru_cache(maxsize=None)``.

    >>> calls = []
    >>> @stored
    ... def square(n):
    ...     calls.append(n)
    ...     return n * n
    >>> square(12), square(12), calls
    (144, 144, [12])
    """
    name = f"{func.__module__}.{func.__qualname__}"
    memo: dict[str, Any] = {}

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        key = f"{name}{args!r}{sorted(kwargs.items())!r}"
        if key in memo:
            return memo[key]
        found, value = _read(key) if enabled() else (False, None)
        if not found:
            value = func(*args, **kwargs)
            if writable():
                _write(key, value)
        memo[key] = value
        return value

    wrapper.cache_clear = memo.clear  # type: ignore[attr-defined]
    return wrapper
