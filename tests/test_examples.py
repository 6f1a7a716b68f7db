"""Every Python example of the README and of docs/ runs as written.

The ``python`` code blocks of each page are run in order in one fresh namespace (a page's later
blocks may use what its earlier ones defined), in a fresh interpreter so that nothing of the test
session leaks in.
"""

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def blocks(page: Path) -> list[str]:
    return re.findall(r"^```python\n(.*?)^```", page.read_text(encoding="utf-8"), re.S | re.M)


@pytest.mark.parametrize("page", [p for p in PAGES if blocks(p)], ids=lambda p: p.relative_to(ROOT).as_posix())
def test_the_examples_of_the_page_run(page):
    code = "\n".join(blocks(page))
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert done.returncode == 0, f"{page.name}: {done.stderr[-2000:]}"


def test_the_readme_has_an_api_tour():
    assert blocks(ROOT / "README.md"), "the README's API tour is a python block"
