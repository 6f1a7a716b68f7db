"""The registry of generated artifacts: what is generated, from which derivation, how it is checked.

Every file under ``src/contensou_sym`` that is written by code rather than by hand is an
:class:`Artifact` of :data:`ARTIFACTS`: its path, the module whose derivation it comes from, the
function that returns its text, and, for fitted or measured data, a check of the committed
numbers.  ``contensou-sym regenerate`` rewrites every artifact from its derivation;
``contensou-sym regenerate --check`` writes nothing and fails (with a diff, and the command that
fixes it) when a committed file is not what its derivation gives or when committed data no
longer passes its check.

Every text is a function of the source alone: grids, constants and coefficients are computed in
exact or mpmath arithmetic and rounded once, never by this machine's libm
(``tests/test_portable_artifacts.py`` builds every artifact under a libm one ulp off).  Texts and
checks are kept in the derivation store (:mod:`.store`) under the source's hash and the committed
data's fingerprint, so a second check of the same source reads them.

Four artifacts hold data that is not derived text:

* the ladder of rational laws and the split ladder (fits: Remez, minutes; refit with
  ``python -m contensou_sym.generate.ladder_laws`` and ``python -m contensou_sym.generate.split_laws``): their checks
  re-derive the coefficients from the committed free ones and re-compute each certified maximum
  where it was found (:func:`contensou_sym.generate.ladder_laws.ladder_data_problems`,
  :func:`contensou_sym.generate.split_laws.data_problems`), so a changed digit fails;
* the fits of the exact Hertz kernels (Remez, a minute; refit with
  ``python -m contensou_sym.generate.friction_kernels``): the maximum of each rounded polynomial's
  error is located again (:func:`contensou_sym.generate.friction_kernels.data_problems`);
* the slip-model bounds (measured by float64 sweeps, whose last bits differ between machines;
  re-measure with ``python -m contensou_sym.generate.model_choice``): checked as a property on a fresh
  sweep (:func:`contensou_sym.generate.model_choice.data_problems`).

To add an artifact: write a function returning the file's text in the module that derives its
content (printing expression trees with SymPy's printers), and add one :class:`Artifact` line
below.  Its consumer imports the generated module; hand-written modules hold no derived numbers.
"""

from __future__ import annotations

import difflib
import hashlib
import importlib
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from ..base.store import stored
from ..base.args import choice

__all__ = ["Artifact", "ARTIFACTS", "TARGETS", "artifact", "is_current", "regenerate"]

PACKAGE_DIR = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Artifact:
    """A generated file: ``path`` (relative to the package), ``source`` (the module holding its
    derivation), ``builder`` (the name of the function in ``source`` that returns its text),
    ``recertify`` (optional: a function in ``source`` returning the problems of committed fit
    data, checked in addition to the text), ``fix`` (the command that rewrites it).

    >>> a = artifact("numeric/_sphere_generated.py")
    >>> a
    Artifact(path='numeric/_sphere_generated.py', source='generate.sphere_constants', builder='numeric_source', recertify=None, fix='contensou-sym regenerate')
    >>> a.text() == a.committed(), a.problems()
    (True, [])
    """

    path: str
    source: str
    builder: str
    recertify: str | None = None
    fix: str = "contensou-sym regenerate"

    def _function(self, name: str) -> Callable:
        return getattr(importlib.import_module(f"contensou_sym.{self.source}"), name)

    def text(self) -> str:
        """The file's text as the derivation gives it (kept in the derivation store)."""
        return _text(self.path, _data_fingerprint())

    def problems(self) -> list[str]:
        """What the committed fit data fails (empty when it certifies, or when nothing is fitted)."""
        return list(_problems(self.path, _data_fingerprint())) if self.recertify else []

    def committed(self) -> str:
        path = PACKAGE_DIR / self.path
        return path.read_text(encoding="utf-8") if path.exists() else ""


ARTIFACTS: tuple[Artifact, ...] = (
    Artifact("generate/_friction_kernel_data.py", "generate.friction_kernels", "committed_data_source", "data_problems",
             fix="python -m contensou_sym.generate.friction_kernels"),
    Artifact("numeric/_friction_generated.py", "generate.friction_kernels", "numeric_source"),
    Artifact("generate/_ladder_data.py", "generate.ladder_laws", "committed_ladder_data_source", "ladder_data_problems",
             fix="python -m contensou_sym.generate.ladder_laws"),
    Artifact("numeric/_laws_generated.py", "generate.ladder_laws", "numeric_source"),
    Artifact("generate/_split_ladder_data.py", "generate.split_laws", "committed_data_source", "data_problems", fix="python -m contensou_sym.generate.split_laws"),
    Artifact("numeric/_split_laws_generated.py", "generate.split_laws", "numeric_source"),
    Artifact("numeric/_sphere_generated.py", "generate.sphere_constants", "numeric_source"),
    Artifact("numeric/_psi_generated.py", "generate.asymptotic_constants", "psi_source"),
    Artifact("numeric/_asymptotics_generated.py", "generate.asymptotic_constants", "numeric_source"),
    Artifact("numeric/_slip_model_generated.py", "generate.model_choice", "build_module"),
    Artifact("numeric/_slip_model_measured.py", "generate.model_choice", "committed_data_source", "data_problems",
             fix="python -m contensou_sym.generate.model_choice"),
    Artifact("generate/_uniform_kernel_data.py", "generate.uniform_kernels", "committed_data_source", "data_problems",
             fix="python -m contensou_sym.generate.uniform_kernels"),
    Artifact("numeric/_uniform_generated.py", "generate.uniform_kernels", "numeric_source"),
    Artifact("c/contensou.h", "generate.c_export", "header_source"),
    Artifact("c/contensou.c", "generate.c_export", "c_source"),
)

def _data_fingerprint() -> str:
    """SHA-256 of the committed data the builders read (the upper-case names of every fitted or
    measured module, as loaded): a stored text or check is reused only for the same data, also
    when a test has replaced some of it in memory."""
    digest = hashlib.sha256()
    for a in ARTIFACTS:
        if a.recertify:
            module = importlib.import_module("contensou_sym." + a.path[:-3].replace("/", "."))
            digest.update(repr(sorted((k, v) for k, v in vars(module).items() if k.isupper())).encode())
    return digest.hexdigest()


@stored
def _text(path: str, data: str) -> str:
    a = artifact(path)
    return a._function(a.builder)()


@stored
def _problems(path: str, data: str) -> tuple[str, ...]:
    a = artifact(path)
    return tuple(a._function(a.recertify)())


#: path → the function returning its text (the registry seen as a table)
TARGETS: dict[str, Callable[[], str]] = {a.path: a.text for a in ARTIFACTS}


def artifact(path: str) -> Artifact:
    """The registered artifact at ``path`` (relative to the package directory).

    >>> artifact("generate/_ladder_data.py").recertify
    'ladder_data_problems'
    >>> artifact("numeric/nothing.py")
    Traceback (most recent call last):
        ...
    ValueError: path must be one of 'generate/_friction_kernel_data.py', ..., got 'numeric/nothing.py'
    """
    by_path = {a.path: a for a in ARTIFACTS}
    return by_path[choice("path", path, by_path)]


def is_current(path: str) -> bool:
    """Is the committed artifact at ``path`` what its derivation writes (and, for fit data, does
    it still certify)?

    >>> is_current("numeric/_sphere_generated.py")
    True
    """
    a = artifact(path)
    return a.committed() == a.text() and not a.problems()


def regenerate(check: bool = False, stream=sys.stdout) -> int:
    """Rewrite every registered artifact; with ``check``, write nothing and return 1 (with a
    unified diff or the failed certificates, and the command that fixes it) if any differs.

    >>> import io
    >>> from unittest import mock
    >>> out = io.StringIO()
    >>> with mock.patch("contensou_sym.generate.codegen.ARTIFACTS", (artifact("numeric/_sphere_generated.py"),)):
    ...     regenerate(check=True, stream=out)          # check: writes nothing
    0
    >>> print(out.getvalue().strip())
    up to date: src/contensou_sym/numeric/_sphere_generated.py
    """
    stale = 0
    for a in ARTIFACTS:
        path = PACKAGE_DIR / a.path
        shown = path.relative_to(PACKAGE_DIR.parent.parent)
        new, old = a.text(), a.committed()
        problems = a.problems() if check else []
        if old == new and not problems:
            print(f"up to date: {shown}", file=stream)
            continue
        if check:
            stale += 1
            diff = difflib.unified_diff(old.splitlines(True), new.splitlines(True),
                                        f"{a.path} (committed)", f"{a.path} (from the derivation)", n=2)
            stream.writelines(list(diff)[:400])
            for p in problems:
                print(f"  does not certify: {p}", file=stream)
            print(f"\nSTALE: {a.path}; run `{a.fix}` to update it", file=stream)
        else:
            path.write_text(new, encoding="utf-8")
            print(f"wrote {shown}", file=stream)
    return 1 if stale else 0
