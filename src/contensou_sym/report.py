"""``contensou-sym report``: run every derivation script and collect what it prints.

The scripts in ``derivations/`` are the teaching reference: one per step of the paper, each in
percent-cell format.  The report is one Markdown file per script (its source cells interleaved
with nothing but its printed LaTeX output) and an ``index.md``.
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path


def scripts(folder: Path) -> list[Path]:
    """The numbered derivation scripts, in order."""
    return sorted(p for p in folder.glob("[0-9][0-9]_*.py"))


def run_script(path: Path, timeout: float = 300) -> tuple[int, str, float]:
    """Run one script in a fresh interpreter; (exit code, stdout + stderr, seconds)."""
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, str(path)], capture_output=True, text=True, timeout=timeout,
                          cwd=path.parent.parent)
    return proc.returncode, proc.stdout + proc.stderr, time.perf_counter() - t0


def run(out_dir: str = "derivations/report", folder: str | None = None) -> int:
    """Run all scripts, write ``out_dir/NN_name.md`` and ``index.md``; exit 1 if any script failed."""
    src = Path(folder) if folder else Path(out_dir).resolve().parent
    if not src.is_dir() or not scripts(src):
        print(f"no derivation scripts found in {src}", file=sys.stderr)
        return 2
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    index, failed = ["# Derivation report", ""], 0
    todo = scripts(src)
    for i, path in enumerate(todo, 1):
        print(f"[{i}/{len(todo)}] {path.name} ...", end="", flush=True)
        rc, text, dt = run_script(path)
        failed += rc != 0
        status = "ok" if rc == 0 else f"FAILED (exit {rc})"
        print(f" {status} in {dt:.1f} s", flush=True)
        (out / f"{path.stem}.md").write_text(
            f"# {path.name}\n\n{status}, {dt:.1f} s\n\n```\n{text}```\n", encoding="utf-8")
        index.append(f"- [{path.name}]({path.stem}.md): {status}, {dt:.1f} s")
    (out / "index.md").write_text("\n".join(index) + "\n", encoding="utf-8")
    print(f"report written to {out}/index.md")
    return 1 if failed else 0
