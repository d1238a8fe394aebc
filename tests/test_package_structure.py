"""The package's shape (issue 22): no import cycle, small subpackages that say what they are, the fit
loads without the simulator, and the repository files a newcomer expects."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "host" / "src"
PKG = SRC / "magloc"


def _module_name(path: Path) -> str:
    parts = path.relative_to(SRC).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in PKG.rglob("*.py")}


def _type_checking_nodes(tree: ast.AST) -> set[int]:
    skip = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            skip.update(id(n) for n in ast.walk(node))
    return skip


def import_graph() -> dict[str, set[str]]:
    """module -> the package modules it imports anywhere in its file (functions too), but for ``if
    TYPE_CHECKING:`` blocks. ``from a import b`` counts as importing ``a.b`` where that is a module."""
    mods = _modules()

    def owner(name: str) -> str | None:
        while name and name not in mods:
            name = name.rpartition(".")[0]
        return name or None

    graph = {}
    for mod, path in mods.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        skip = _type_checking_nodes(tree)
        deps = set()
        for node in ast.walk(tree):
            if id(node) in skip:
                continue
            if isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").startswith("magloc"):
                for alias in node.names:
                    sub = f"{node.module}.{alias.name}"
                    deps.add(sub if sub in mods else owner(node.module))
            elif isinstance(node, ast.Import):
                deps.update(owner(a.name) for a in node.names if a.name.startswith("magloc"))
            elif isinstance(node, ast.ImportFrom) and node.level:
                raise AssertionError(f"{path}: relative import (the package uses absolute imports)")
        graph[mod] = {d for d in deps if d and d != mod}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan, iterative)."""
    index, low, on, stack, out, counter = {}, {}, set(), [], [], [0]

    def visit(root):
        work = [(root, iter(sorted(graph.get(root, ()))))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is None:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        x = stack.pop()
                        on.discard(x)
                        comp.append(x)
                        if x == v:
                            break
                    if len(comp) > 1:
                        out.append(sorted(comp))
            elif w not in index:
                index[w] = low[w] = counter[0]
                counter[0] += 1
                stack.append(w)
                on.add(w)
                work.append((w, iter(sorted(graph.get(w, ())))))
            elif w in on:
                low[v] = min(low[v], index[w])

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_cycle_finder_finds_a_cycle():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_no_import_cycle_counting_imports_inside_functions():
    graph = import_graph()
    assert "magloc.localize.fit.dipole" in graph  # the walk saw the package
    assert cycles(graph) == []


def test_importing_the_layout_or_the_fit_loads_no_simulator():
    code = (
        "import sys, magloc.layout, magloc.localize.fit.dipole, magloc.localize.fit.lm_frame;"
        "print(sorted(m for m in sys.modules if m.startswith('magloc.sim')))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def _subpackages() -> list[Path]:
    return sorted(p.parent for p in PKG.rglob("__init__.py"))


@pytest.mark.parametrize("pkg", _subpackages(), ids=lambda p: str(p.relative_to(SRC)))
def test_every_subpackage_is_small_and_says_what_it_is(pkg):
    files = sorted(pkg.glob("*.py"))
    assert len(files) <= 14, f"{pkg}: {len(files)} modules (its __init__ counted)"
    init = ast.parse((pkg / "__init__.py").read_text(encoding="utf-8"))
    doc = ast.get_docstring(init)
    assert doc and len(doc.split()) >= 5, f"{pkg}/__init__.py says nothing of what the subpackage is for"


@pytest.mark.parametrize("pkg", [_module_name(p / "__init__.py") for p in _subpackages()])
def test_every_subpackage_exports_its_public_names(pkg):
    import importlib

    mod = importlib.import_module(pkg)
    assert mod.__all__, pkg
    for name in mod.__all__:
        assert getattr(mod, name) is not None, f"{pkg}.{name}"


def test_repository_files():
    readme = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    assert len(readme) <= 200
    assert (ROOT / "LICENSE").is_file()
    assert not (ROOT / "setup.py").exists() and not (ROOT / "MANIFEST.in").exists()
