"""The reference pipeline's import structure: no module imports a script or another module's private name, and
the modules of ``examples/sard`` import each other without a cycle (lazy imports inside functions included)."""

from __future__ import annotations

import ast
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"
PACKAGE = EXAMPLES / "sard"
SCRIPTS = {p.stem for p in EXAMPLES.glob("*.py")}


def _imports(path: Path) -> list[tuple[str, list[str]]]:
    """``(module, names)`` of every import in ``path``, relative imports resolved to ``sard.<module>``."""
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out += [(a.name, []) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = "sard" + (f".{node.module}" if node.module else "")
                names = [a.name for a in node.names]
                if node.module is None:  # from . import x, y: each a module of the package
                    out += [(f"sard.{n}", []) for n in names]
                    continue
                out.append((base, names))
            else:
                out.append((node.module or "", [a.name for a in node.names]))
    return out


def _graph() -> dict[str, set[str]]:
    graph = {}
    for path in sorted(PACKAGE.glob("*.py")):
        name = "sard" if path.stem == "__init__" else f"sard.{path.stem}"
        graph[name] = {m for m, _ in _imports(path) if m.startswith("sard.") and m != name}
    return graph


def test_no_module_imports_a_script_or_a_private_name() -> None:
    for path in [*sorted(PACKAGE.glob("*.py")), *sorted(EXAMPLES.glob("*.py"))]:
        source = path.read_text()
        assert "sys.path" not in source, f"{path.name} edits sys.path"
        for module, names in _imports(path):
            assert module.split(".")[0] not in SCRIPTS, f"{path.name} imports the script {module}"
            private = [n for n in names if n.startswith("_")]
            assert not private, f"{path.name} imports private names {private} from {module}"
            assert not any(part.startswith("_") for part in module.split(".") if part != "__future__"), \
                f"{path.name} imports the private module {module}"


def test_the_pipeline_has_no_import_cycle() -> None:
    graph = _graph()
    assert {"sard.robots", "sard.tasks", "sard.observations", "sard.gait", "sard.methods"} <= set(graph)
    state: dict[str, int] = {}  # 1: on the current path, 2: done

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph.get(node, ())):
            assert state.get(nxt) != 1, f"import cycle: {' -> '.join([*path, node, nxt])}"
            if nxt not in state:
                visit(nxt, [*path, node])
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node, [])


def test_the_core_adapters_and_benchmarks_import_no_private_name() -> None:
    root = EXAMPLES.parent
    paths = [*sorted((root / "src").rglob("*.py")), *sorted((root / "adapters").rglob("*.py")),
             *sorted((root / "benchmarks").rglob("*.py"))]
    assert len(paths) > 20
    for path in paths:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module != "__future__":
                private = [a.name for a in node.names if a.name.startswith("_")]
                assert not private, f"{path.relative_to(root)} imports private names {private} from {node.module}"
