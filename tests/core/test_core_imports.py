"""The core package's imports: no import cycle between its modules; `import symdesign` needs no torch or mujoco."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parents[2] / "src"


def module_name(path: Path) -> str:
    """``symdesign.groups.dihedral`` for ``src/symdesign/groups/dihedral.py``; a package for its ``__init__.py``."""
    parts = path.relative_to(SRC).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path: Path, modules: set[str]) -> set[str]:
    """The core modules ``path`` imports at run time, at module level or inside a function (not under
    ``if TYPE_CHECKING:``)."""
    tree = ast.parse(path.read_text())
    typing_only = {id(n) for node in ast.walk(tree) if isinstance(node, ast.If) and "TYPE_CHECKING" in
                   ast.unparse(node.test) for n in ast.walk(node)}
    name = module_name(path)
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    out = set()
    for node in ast.walk(tree):
        if id(node) in typing_only or not isinstance(node, ast.ImportFrom):
            continue
        base = package.split(".")[: len(package.split(".")) + 1 - node.level] if node.level else []
        target = ".".join([*base, node.module] if node.module else base)
        for alias in node.names:
            hit = next((t for t in (f"{target}.{alias.name}", target) if t in modules), None)
            if hit is not None and hit != name:
                out.add(hit)
    return out


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Every cycle met by a depth-first walk of ``graph`` (empty exactly when the graph is acyclic)."""
    found, stack, seen = [], [], set()

    def walk(u: str) -> None:
        seen.add(u)
        stack.append(u)
        for v in sorted(graph[u]):
            if v in stack:
                found.append([*stack[stack.index(v):], v])
            elif v not in seen:
                walk(v)
        stack.pop()

    for u in sorted(graph):
        if u not in seen:
            walk(u)
    return found


def test_cycles_finds_a_cycle():
    assert cycles({"a": {"b"}, "b": {"a"}}) == [["a", "b", "a"]]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_the_core_has_no_import_cycle():
    paths = sorted((SRC / "symdesign").rglob("*.py"))
    modules = {module_name(p) for p in paths}
    graph = {module_name(p): imports(p, modules) for p in paths}
    assert "symdesign.lattice" in graph["symdesign.multispace"]  # the walk sees the imports
    assert "symdesign.lattice" not in set().union(*(graph[m] for m in modules if m.startswith("symdesign.groups")))
    assert cycles(graph) == []


def test_the_core_imports_without_torch_or_mujoco():
    code = "import sys, symdesign; bad = {'torch', 'mujoco'} & set(sys.modules); assert not bad, bad"
    subprocess.run([sys.executable, "-c", code], check=True, cwd=SRC.parent)
