"""Every docstring example sits under an ``Examples`` heading, so the API reference renders it as code.

A ``>>>`` line that is not under a numpy-style ``Examples`` / ``--------`` heading renders as nested block quotes in
the mkdocstrings reference.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FILES = sorted([*(ROOT / "src" / "symdesign").rglob("*.py"), *(ROOT / "adapters").rglob("*.py")])


def examples_outside_heading(source: str) -> list[int]:
    """Line numbers of docstrings whose first ``>>>`` comes before (or without) an ``Examples`` heading."""
    bad = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef, ast.Module)):
            continue
        doc = ast.get_docstring(node, clean=True)
        if not doc or ">>>" not in doc:
            continue
        heading = re.search(r"^Examples\n-{3,}$", doc, flags=re.M)
        if heading is None or heading.start() > doc.index(">>>"):
            bad.append(getattr(node, "lineno", 0))
    return bad


def test_examples_outside_heading():
    q = '"' * 3
    assert examples_outside_heading(f"{q}Module.\n\n>>> 1\n1\n{q}\n") == [0]
    good = f"def f():\n    {q}Doc.\n\n    Examples\n    --------\n    >>> 1\n    1\n    {q}\n"
    assert examples_outside_heading(good) == []
    assert examples_outside_heading(good.replace("Examples", "Notes")) == [1]


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_docstring_examples_have_a_heading(path):
    bad = examples_outside_heading(path.read_text())
    assert not bad, f"{path.relative_to(ROOT)}: docstrings at lines {bad} show >>> examples before an Examples heading"
