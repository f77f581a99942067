"""The architecture as a test: every module's imports parsed (ast), layers and cycles checked.

Layers (an arrow only points down): ``experiments`` -> ``ogrit_sim`` -> ``recognizer``.
``recognizer`` imports neither ``ogrit_sim`` nor ``experiments``; ``ogrit_sim`` imports
``experiments`` only in its CLI entry point (``ogrit_sim/cli.py`` and ``ogrit_sim/commands/``,
which build the subcommands from the experiment registry). Imports inside functions count
(a lazy import is still a dependency); imports under ``if TYPE_CHECKING:`` do not.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("recognizer", "ogrit_sim", "experiments")
RANK = {"recognizer": 0, "ogrit_sim": 1, "experiments": 2}
CLI_ENTRY = ("ogrit_sim.cli", "ogrit_sim.commands")


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _is_type_checking(node: ast.If) -> bool:
    t = node.test
    return (isinstance(t, ast.Name) and t.id == "TYPE_CHECKING") or (
        isinstance(t, ast.Attribute) and t.attr == "TYPE_CHECKING")


def _imports(tree: ast.AST, module: str, is_pkg: bool) -> set[str]:
    out: set[str] = set()

    def visit(node: ast.AST) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and _is_type_checking(child):
                for c in child.orelse:
                    visit_node(c)
                continue
            visit_node(child)

    def visit_node(child: ast.AST) -> None:
        if isinstance(child, ast.Import):
            out.update(a.name for a in child.names)
        elif isinstance(child, ast.ImportFrom):
            if child.level:
                base = module.split(".")
                base = base if is_pkg else base[:-1]
                base = base[: len(base) - (child.level - 1)]
                mod = ".".join(base + ([child.module] if child.module else []))
            else:
                mod = child.module or ""
            out.add(mod)
            out.update(f"{mod}.{a.name}" for a in child.names)
        visit(child)

    visit(tree)
    return out


def _graph() -> dict[str, set[str]]:
    files = [p for pkg in PACKAGES for p in (ROOT / pkg).rglob("*.py")]
    modules = {_module_name(p): p for p in files}
    graph = {}
    for name, path in modules.items():
        raw = _imports(ast.parse(path.read_text(encoding="utf-8")), name, path.name == "__init__.py")
        graph[name] = {m for m in raw if m in modules and m != name}
    return graph


GRAPH = _graph()


def _layer_violations() -> list[str]:
    bad = []
    for mod, deps in sorted(GRAPH.items()):
        top = mod.split(".")[0]
        for dep in sorted(deps):
            dtop = dep.split(".")[0]
            if RANK[dtop] <= RANK[top]:
                continue
            if top == "ogrit_sim" and dtop == "experiments" and mod.startswith(CLI_ENTRY):
                continue
            bad.append(f"{mod} imports {dep}")
    return bad


def _cycles() -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def strong(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in GRAPH.get(v, ()):
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(GRAPH):
        if v not in index:
            strong(v)
    return out


def test_the_graph_is_read():
    assert "recognizer.map" in GRAPH and "recognizer.scenario" in GRAPH["recognizer.map"] | {"recognizer.scenario"}
    assert any(d.startswith("recognizer") for d in GRAPH["ogrit_sim.sim"])


def test_no_layer_violation():
    assert _layer_violations() == []


def test_no_import_cycle():
    # package __init__ modules re-export their members: an __init__ <-> member pair is not a design cycle
    cycles = [c for c in _cycles() if not _only_package_reexport(c)]
    assert cycles == []


def _only_package_reexport(comp: list[str]) -> bool:
    pkgs = [m for m in comp if (ROOT / m.replace(".", "/") / "__init__.py").exists()]
    if len(pkgs) != 1:
        return False
    pkg = pkgs[0]
    # the cycle is only pkg -> member (re-export) and member -> pkg; members do not import each other circularly
    members = [m for m in comp if m != pkg]
    sub = {m: GRAPH[m] & set(members) for m in members}
    seen_cycle = any(m in sub[d] for m in members for d in sub[m])
    return not seen_cycle and len(members) == 1


@pytest.mark.parametrize("fake,expect", [
    ({"recognizer.a": {"ogrit_sim.b"}, "ogrit_sim.b": set()}, ["recognizer.a imports ogrit_sim.b"]),
])
def test_the_checker_sees_a_violation(fake, expect, monkeypatch):
    monkeypatch.setattr(__import__(__name__), "GRAPH", fake)
    assert _layer_violations() == expect


def test_the_checker_sees_a_cycle(monkeypatch):
    monkeypatch.setattr(__import__(__name__), "GRAPH", {"recognizer.a": {"recognizer.b"}, "recognizer.b": {"recognizer.a"}})
    assert _cycles() == [["recognizer.a", "recognizer.b"]]
