"""The package's layers point one way: no import cycle (imports inside functions counted), and the
configs import nothing above them."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import starcraft_rl

PACKAGE = Path(starcraft_rl.__file__).resolve().parent


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def import_graph() -> dict[str, set[str]]:
    """module -> the package's modules it imports anywhere in its file (functions included), and those
    it names for importlib (``_entry_point("starcraft_rl.run.train", ...)``,
    ``"starcraft_rl.run.evaluate:check_paths"``: cli/ imports its commands so); an import of ``a.b.c`` counts as one of the deepest module of the package that
    exists."""
    files = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    graph: dict[str, set[str]] = {name: set() for name in files}
    for name, path in files.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        for node in ast.walk(ast.parse(path.read_text())):
            targets = []
            if isinstance(node, ast.Import):
                targets = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    base = ".".join(package.split(".")[: len(package.split(".")) - node.level + 1] + ([base] if base else []))
                targets = [f"{base}.{alias.name}" for alias in node.names] + [base]
            elif isinstance(node, ast.Constant) and isinstance(node.value, str):
                if re.fullmatch(r"starcraft_rl(\.\w+)+:\w+", node.value):  # "module:function"
                    targets = [node.value.partition(":")[0]]
            elif isinstance(node, ast.Call) and getattr(node.func, "id", getattr(node.func, "attr", "")) in (
                    "_entry_point", "import_module") and node.args and isinstance(node.args[0], ast.Constant):
                targets = [str(node.args[0].value)]
            for target in targets:
                while target and target not in files:
                    target = target.rpartition(".")[0]
                if target and target != name and target.startswith("starcraft_rl"):
                    graph[name].add(target)
    # a package's own __init__ importing its submodules is the package's face, not a layer
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_package_has_no_import_cycle():
    assert cycles(import_graph()) == []


def test_the_cycle_finder_finds_one():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_the_configs_import_nothing_above_them():
    above = ("run", "viz", "agent", "envs", "report", "sweep", "cli", "learn")
    imported = import_graph()["starcraft_rl.config"]
    assert not [m for m in imported if m.split(".")[1:2] and m.split(".")[1] in above], imported


def test_the_registry_and_the_game_settings_import_nothing_of_the_package():
    """config.py reads them; neither may pull in numba (``scrl --help`` compiles nothing)."""
    graph = import_graph()
    assert graph["starcraft_rl.registry"] == set()
    assert graph["starcraft_rl.sim.settings"] == set()
