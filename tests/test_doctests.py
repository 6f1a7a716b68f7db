"""The ``>>>`` examples of the package's docstrings run, and every public function and class has one.

One test per module runs its doctests (``doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE``), in
the module's own namespace (an example uses the module's names without importing them).  Modules
of the package are every ``.py`` file under ``src/contensou_sym`` but the scripts of
``teach/derivations/`` and the generated or committed data (``_*_generated.py``, :data:`DATA`).
An example marked ``# doctest: +SKIP`` (a fit or a benchmark of minutes) is shown, not run.

The coverage test asks, of each module, that every name of its ``__all__`` (or, without
``__all__``, every public name) that is a function or a class defined in that module carries at
least one ``>>>`` example in its docstring, but for

* :data:`PENDING`: modules being rewritten, not yet covered (empty now);
* :data:`NEVER`: what is never given an example: the registered checks of
  ``verification/checks/`` (each is run by ``contensou-sym verify`` and its tests, and a check's
  docstring is the claim it checks) and the command lines (``cli.py``, the ``main`` of each tool
  and of the modules run by ``python -m``).
"""

from __future__ import annotations

import doctest
import fnmatch
import importlib
import inspect
from pathlib import Path

import pytest

import contensou_sym

PACKAGE = Path(contensou_sym.__file__).resolve().parent
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE

#: committed data, not code (and the generated modules, ``_*_generated.py``)
DATA = ("generate/_ladder_data.py", "generate/_split_ladder_data.py", "generate/_friction_kernel_data.py",
        "generate/_uniform_kernel_data.py", "numeric/_slip_model_measured.py")

#: Modules (paths under src/contensou_sym, fnmatch patterns) whose examples are not written yet:
#: none; a module being rewritten may stand here while its examples wait.
PENDING: tuple[str, ...] = ()

#: Never given examples (permanent): the registered checks (modules, patterns) and the command
#: lines (modules, or ``module:name`` for one function: the ``main`` of the tools and of the
#: modules run by ``python -m``).
NEVER = (
    "verification/checks/*",
    "cli.py", "__main__.py",
    "tools/*:main", "tools/mujoco_table.py:scene_main", "proofs/ladders.py:main",
    "generate/ladder_laws.py:main", "generate/friction_kernels.py:main", "generate/uniform_kernels.py:main",
    "generate/split_laws.py:main",
)


def _relative(path: Path) -> str:
    return path.relative_to(PACKAGE).as_posix()


def _is_module(rel: str) -> bool:
    name = rel.rpartition("/")[2]
    return not (rel.startswith("teach/derivations/") or rel in DATA
                or (name.startswith("_") and name.endswith("_generated.py")))


MODULES = sorted(rel for rel in map(_relative, PACKAGE.rglob("*.py")) if _is_module(rel))


def _matches(rel: str, patterns) -> bool:
    return any(fnmatch.fnmatch(rel, p) for p in patterns if ":" not in p)


def _import(rel: str):
    dotted = rel[:-len(".py")].replace("/", ".")
    dotted = dotted[:-len(".__init__")] if dotted.endswith(".__init__") else dotted
    return importlib.import_module(f"contensou_sym.{dotted}" if dotted != "__init__" else "contensou_sym")


@pytest.mark.parametrize("rel", [m for m in MODULES if not _matches(m, NEVER)])
def test_the_examples_of_the_module_run(rel):
    module = _import(rel)
    result = doctest.testmod(module, optionflags=FLAGS, report=True, verbose=False)
    assert result.failed == 0, f"{rel}: {result.failed} of {result.attempted} examples failed (output above)"


def _documented(module) -> list[str]:
    """The names of ``module`` that need an example: functions and classes defined there."""
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n in vars(module) if not n.startswith("_")]
    out = []
    for name in names:
        obj = getattr(module, name)
        if (inspect.isclass(obj) or inspect.isfunction(obj) or inspect.isfunction(inspect.unwrap(obj))
                or callable(obj) and hasattr(obj, "py_func")) \
                and getattr(obj, "__module__", None) == module.__name__:
            out.append(name)
    return out


def _never(rel: str, name: str) -> bool:
    return any(fnmatch.fnmatch(f"{rel}:{name}", p) for p in NEVER if ":" in p)


def missing_examples() -> dict[str, list[str]]:
    """module → its names without a ``>>>`` example (PENDING and NEVER left out)."""
    out = {}
    for rel in MODULES:
        if _matches(rel, PENDING) or _matches(rel, NEVER):
            continue
        module = _import(rel)
        names = [n for n in _documented(module)
                 if not _never(rel, n) and ">>>" not in (inspect.getdoc(getattr(module, n)) or "")]
        if names:
            out[rel] = names
    return out


def test_every_public_function_and_class_has_an_example():
    assert missing_examples() == {}


def test_the_exclusions_name_real_modules():
    for pattern in PENDING + NEVER:
        path = pattern.partition(":")[0]
        assert any(fnmatch.fnmatch(m, path) for m in MODULES), pattern
