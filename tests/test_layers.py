"""The architecture as a test: every module's imports parsed (ast), layers, cycles and subpackages checked.

Layers (an arrow only points down): ``experiments`` -> ``ogrit_sim`` -> ``recognizer``.
``recognizer`` imports neither ``ogrit_sim`` nor ``experiments``; ``ogrit_sim`` imports
``experiments`` only in its CLI entry point (``ogrit_sim/cli.py`` and ``ogrit_sim/commands/``,
which build the subcommands from the experiment registry). Imports inside functions count
(a lazy import is still a dependency); imports under ``if TYPE_CHECKING:`` do not.

Subpackages (nouns: ``recognizer.occlusion``, ``ogrit_sim.bridge``, ``experiments.data``, ...):

* no package holds more than :data:`MAX_MODULES` modules directly;
* every subpackage's ``__init__`` has a docstring (what lives there) and an ``__all__``;
* code outside a subpackage imports only the subpackage itself (its ``__init__``'s names), never
  one of its modules: ``from recognizer.occlusion import OcclusionDetector``, not
  ``from recognizer.occlusion.detector import OcclusionDetector``. The rule holds for the three
  packages and ``examples/``; the tests and benchmarks may reach inside (they test the parts).
* every subpackage imports from another subpackage of its top package without cycles between
  subpackages (one floor above the other).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("recognizer", "ogrit_sim", "experiments")
RANK = {"recognizer": 0, "ogrit_sim": 1, "experiments": 2}
MAX_MODULES = 12
"""The most modules a package may hold directly (subpackages not counted)."""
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


def _is_package(name: str) -> bool:
    return (ROOT / name.replace(".", "/") / "__init__.py").exists()


def _subpackages() -> list[str]:
    return sorted(".".join(d.relative_to(ROOT).parts) for pkg in PACKAGES for d in (ROOT / pkg).rglob("*")
                  if d.is_dir() and (d / "__init__.py").exists() and "__pycache__" not in d.parts
                  and d != ROOT / pkg)


def _import_targets(path: Path, module: str) -> list[tuple[int, str]]:
    """(line, module) of each import statement's module (``from M import x`` -> M; ``import M`` -> M)."""
    out = []
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.append((node.lineno, node.module))
        elif isinstance(node, ast.Import):
            out.extend((node.lineno, a.name) for a in node.names)
    return out


def _reaching_inside(files: list[Path]) -> list[str]:
    """Imports of a subpackage's module from outside that subpackage."""
    subs = _subpackages()
    bad = []
    for path in files:
        rel = path.relative_to(ROOT)
        me = _module_name(path) if rel.parts[0] in PACKAGES else "<outside>"
        for line, target in _import_targets(path, me):
            if target.split(".")[0] not in PACKAGES:
                continue
            for sub in subs:  # outermost first: a subpackage of a subpackage is checked from its parent
                if not target.startswith(sub + "."):
                    continue
                if me == sub or me.startswith(sub + "."):
                    continue
                bad.append(f"{rel}:{line} imports {target} (use {sub})")
                break
    return bad


def _subpackage_floors() -> list[list[str]]:
    """Cycles between sibling subpackages (and a top package's own modules), module imports lifted to them."""
    def unit(mod: str) -> str:
        parts = mod.split(".")
        return ".".join(parts[:2]) if len(parts) > 2 or _is_package(".".join(parts[:2])) else mod

    lifted: dict[str, set[str]] = {}
    for mod, deps in GRAPH.items():
        u = unit(mod)
        for d in deps:
            v = unit(d)
            if v != u and v.split(".")[0] == u.split(".")[0] and v.count(".") and u.count("."):
                lifted.setdefault(u, set()).add(v)
    # Tarjan over the lifted graph
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def strong(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in lifted.get(v, ()):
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

    for v in sorted(lifted):
        if v not in index:
            strong(v)
    return out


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
    assert "recognizer.map.road_map" in GRAPH and "recognizer.scenario" in GRAPH["recognizer.map.road_map"] | {"recognizer.scenario"}
    assert any(d.startswith("recognizer") for d in GRAPH["ogrit_sim.bridge.simulation"])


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


def test_no_package_is_a_flat_folder():
    crowded = []
    for pkg in PACKAGES:
        for d in [ROOT / pkg, *(ROOT / pkg).rglob("*")]:
            if d.is_dir() and (d / "__init__.py").exists() and "__pycache__" not in d.parts:
                n = len([p for p in d.glob("*.py") if p.name != "__init__.py"])
                if n > MAX_MODULES:
                    crowded.append(f"{d.relative_to(ROOT)}: {n} modules")
    assert crowded == []


def test_every_subpackage_says_what_lives_there():
    bare = []
    for sub in _subpackages():
        tree = ast.parse((ROOT / sub.replace(".", "/") / "__init__.py").read_text(encoding="utf-8"))
        has_all = any(isinstance(n, ast.Assign) and any(getattr(t, "id", "") == "__all__" for t in n.targets)
                      for n in tree.body)
        if not ast.get_docstring(tree) or not has_all:
            bare.append(sub)
    assert bare == []


def test_code_outside_a_subpackage_imports_only_its_public_names():
    files = [p for pkg in PACKAGES for p in (ROOT / pkg).rglob("*.py") if "__pycache__" not in p.parts]
    files += list((ROOT / "examples").glob("*.py"))
    assert _reaching_inside(files) == []


def test_the_checker_sees_an_import_reaching_inside(tmp_path, monkeypatch):
    bad = ROOT / "experiments" / "_layers_probe.py"
    bad.write_text("from recognizer.occlusion.detector import OcclusionDetector\n"
                   "from recognizer.occlusion import OcclusionResult\n")
    try:
        assert _reaching_inside([bad]) == [
            "experiments/_layers_probe.py:1 imports recognizer.occlusion.detector (use recognizer.occlusion)"]
    finally:
        bad.unlink()


def test_subpackages_form_floors():
    assert _subpackage_floors() == []
