"""The layers of DESIGN.md, enforced: every import (at the top of a module or inside a function)
points to the same layer or a lower one, and the import graph has no circles."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "contensou_sym"

#: folder (or top-level module) → rank; a module may import modules of its rank or lower
LAYERS = {"base": 0, "numeric": 1, "derive": 2, "generate": 3, "proofs": 4, "verification": 5,
          "engines": 5, "teach": 6, "tools": 7, "cli": 8, "__main__": 8, "__init__": 8}
#: apart: imports nothing of the package; who may import it
APART = {"reference": "verification"}


def _modules() -> dict[str, Path]:
    out = {}
    for path in PACKAGE.rglob("*.py"):
        rel = path.relative_to(PACKAGE).with_suffix("")
        if rel.parts[:2] == ("teach", "derivations"):
            continue   # scripts, run by the report (they import the public names)
        parts = list(rel.parts)
        if parts[-1] == "__init__" and len(parts) > 1:
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _layer(module: str) -> str:
    return module.split(".")[0]


def _imports(module: str, path: Path, known: set[str]) -> set[str]:
    """The package modules that ``module`` imports, anywhere in its source."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found = set()
    for node in ast.walk(tree):
        names = []
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".") if package else []
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            elif (node.module or "").startswith("contensou_sym"):
                target = node.module[len("contensou_sym") + 1:]
            else:
                continue
            subs = [f"{target}.{a.name}" if target else a.name for a in node.names]
            # ``from pkg import a, b``: the submodules a, b; the package itself only for its own names
            names = [n for n in subs if n in known] or [target]
        elif isinstance(node, ast.Import):
            names = [a.name[len("contensou_sym") + 1:] for a in node.names if a.name.startswith("contensou_sym.")]
        for name in names:
            while name and name not in known:    # a name inside a module: the module itself
                name = name.rpartition(".")[0]
            if name and name != module:
                found.add(name)
    return found


MODULES = _modules()
GRAPH = {m: _imports(m, p, set(MODULES)) for m, p in MODULES.items()}


def _rank(module: str) -> int:
    return LAYERS[_layer(module)]


@pytest.mark.parametrize("module", sorted(m for m in MODULES if _layer(m) not in APART))
def test_imports_point_down(module):
    up = sorted(t for t in GRAPH[module] if _layer(t) not in APART and _rank(t) > _rank(module))
    assert not up, f"{module} (layer {_layer(module)}) imports a higher layer: {up}"


@pytest.mark.parametrize("module", sorted(APART))
def test_the_reference_stays_apart(module):
    inside = [m for m in MODULES if _layer(m) == module]
    assert all(_layer(t) == module for m in inside for t in GRAPH[m]), \
        f"{module} imports the package: {[(m, sorted(GRAPH[m])) for m in inside]}"
    users = sorted(m for m in MODULES if _layer(m) != module and any(_layer(t) == module for t in GRAPH[m]))
    low = [m for m in users if _layer(m) not in APART and _rank(m) < LAYERS[APART[module]]]
    assert not low, f"{module} is imported below the {APART[module]} layer: {low}"


def test_no_circles():
    state: dict[str, int] = {}
    cycles = []

    def visit(m, stack):
        state[m] = 1
        for t in sorted(GRAPH[m]):
            if state.get(t) == 1:
                cycles.append(stack[stack.index(t):] + [t])
            elif t not in state:
                visit(t, stack + [t])
        state[m] = 2

    for m in sorted(GRAPH):
        if m not in state:
            visit(m, [m])
    assert not cycles, "import circles: " + "; ".join(" → ".join(c) for c in cycles)
