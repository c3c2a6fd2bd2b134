"""The README's code runs as written, and every relative link and image in the README and docs/ resolves."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
_LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def python_blocks(text: str) -> list[str]:
    """The fenced ```python blocks of a Markdown text, in order."""
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


def relative_links(text: str) -> list[str]:
    """The link and image targets of a Markdown text that point into the project (no scheme, no pure anchor)."""
    text = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)  # code blocks hold no links
    out = []
    for target in _LINK.findall(text):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
            continue
        out.append(target.split("#", 1)[0])
    return out


def test_python_blocks():
    assert python_blocks("a\n```python\nx = 1\n```\nb\n```\ny\n```\n") == ["x = 1\n"]


def test_relative_links():
    text = "[a](docs/x.md#s) ![i](img/p.png) [w](https://e.org) [s](#top)\n```\n[c](no.md)\n```\n"
    assert relative_links(text) == ["docs/x.md", "img/p.png"]


def test_readme_code_runs(tmp_path, monkeypatch):
    blocks = python_blocks((ROOT / "README.md").read_text())
    assert len(blocks) >= 2, "the README shows the core and the adapter"
    monkeypatch.chdir(tmp_path)
    namespace: dict = {"__name__": "readme"}
    for block in blocks:
        exec(compile(block, "README.md", "exec"), namespace)  # noqa: S102 - the README's own code
    assert namespace["sd"].stabilizer(namespace["E"]).name == "H_{2,0}"


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(ROOT)))
def test_links_resolve(page):
    missing = [t for t in relative_links(page.read_text()) if t and not (page.parent / t).exists()]
    assert not missing, f"{page.relative_to(ROOT)} links to missing files: {missing}"
