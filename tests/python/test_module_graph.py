"""floatdock's modules import one another without a cycle (read from the sources with ``ast``).

Every import of a floatdock module counts, wherever it is: at module level, inside a function
or under ``if TYPE_CHECKING:``. ``from floatdock.x import name`` depends on ``floatdock.x.name``
when that is a module, else on ``floatdock.x``; importing a module imports its packages first,
which are not counted as dependencies of it (a package's ``__init__`` imports its modules).
The extension ``floatdock._core`` is a leaf.
"""

from __future__ import annotations

import ast
import itertools
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2] / "python" / "floatdock"


def module_files() -> dict[str, tuple[Path, bool]]:
    """Each floatdock module's dotted name: (its file, whether it is a package)."""
    modules = {}
    for path in sorted(ROOT.rglob("*.py")):
        parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
        package = parts[-1] == "__init__"
        modules[".".join(parts[:-1] if package else parts)] = (path, package)
    return modules


def import_graph() -> dict[str, dict[str, int]]:
    """The graph: each module → {floatdock module it imports: line of the first import}."""
    modules = module_files()
    known = set(modules) | {"floatdock._core"}
    graph: dict[str, dict[str, int]] = {}
    for name, (path, package) in modules.items():
        here = name if package else name.rpartition(".")[0]
        edges: dict[str, int] = {}

        def add(target: str, line: int, name: str = name, edges: dict[str, int] = edges) -> None:
            if target in known and target != name:
                edges.setdefault(target, line)

        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
            if isinstance(node, ast.Import):
                for alias in node.names:
                    add(alias.name, node.lineno)
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = here.split(".")[: len(here.split(".")) - node.level + 1]
                    source = ".".join([*base, *([node.module] if node.module else [])])
                else:
                    source = node.module or ""
                for alias in node.names:
                    submodule = f"{source}.{alias.name}"
                    add(submodule if submodule in known else source, node.lineno)
        graph[name] = edges
    return graph


def find_cycle(graph: dict[str, dict[str, int]]) -> list[str] | None:
    """One cycle of the graph as [a, b, ..., a], or None (depth-first search)."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        path.append(node)
        for target in sorted(graph.get(node, {})):
            if state.get(target) == 1:
                return [*path[path.index(target) :], target]
            if target not in state:
                found = visit(target)
                if found:
                    return found
        path.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node)
            if found:
                return found
    return None


def describe(cycle: list[str], graph: dict[str, dict[str, int]]) -> str:
    steps = [f"{a} -> {b} (line {graph[a][b]})" for a, b in itertools.pairwise(cycle)]
    return "import cycle: " + "; ".join(steps)


def test_the_graph_is_read() -> None:
    graph = import_graph()
    assert "floatdock.simulation" in graph["floatdock"]
    assert "floatdock.assembly" in graph["floatdock.simulation"]
    assert "floatdock._core" in graph["floatdock.assembly"]
    assert "floatdock.io.dock" in graph["floatdock.io"]  # a package's relative or absolute
    # A made-up cycle is found and named.
    toy = {"a": {"b": 3}, "b": {"c": 5}, "c": {"a": 7}, "d": {"a": 1}}
    assert find_cycle(toy) == ["a", "b", "c", "a"]
    assert describe(["a", "b", "c", "a"], toy).startswith("import cycle: a -> b (line 3)")


def test_floatdock_modules_import_without_cycles() -> None:
    graph = import_graph()
    cycle = find_cycle(graph)
    assert cycle is None, describe(cycle, graph)
