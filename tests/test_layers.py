"""Imports run one way: the bottom (results, config, errors, symbols), the concepts, the checks, the
claims registry, and ``verify`` on top. A module may import its own layer and the layers below it,
never one above, and the units of one layer import each other without a circle.

Every ``import`` is read from the source (also those inside functions), so a lazy import against the
direction fails as an eager one would.
"""

from __future__ import annotations

import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]

#: the layers, bottom first: each entry is a unit, the first two dotted parts of a module's name
LAYERS: tuple[tuple[str, ...], ...] = (
    ("proofs_check.results", "proofs_check.config", "proofs_check.errors", "proofs_check.symbols", "proofs_check.prose",
     "proofs_check.parallel"),
    ("proofs_check.expressions", "proofs_check.friction", "proofs_check.model"),
    ("proofs_check.modelfile", "proofs_check.examples", "proofs_check.strategies", "proofs_check.paper"),
    ("proofs_check.dynamics", "proofs_check.certified", "proofs_check.hypotheses"),
    ("proofs_check.prediction", "proofs_check.explore", "proofs_check.sweep", "proofs_check.description",
     "proofs_check.demos"),
    ("proofs_check.checks",),
    ("proofs_check.claims",),
    ("verify",),
)
RANK = {unit: rank for rank, units in enumerate(LAYERS) for unit in units}


def unit_of(module: str) -> str:
    """``proofs_check.checks.numeric.bound`` -> ``proofs_check.checks``; ``verify.render.x`` -> ``verify``."""
    parts = module.split(".")
    return "verify" if parts[0] == "verify" else ".".join(parts[:2])


def module_name(path: pathlib.Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def project_imports(text: str, name: str, *, is_package: bool = False) -> set[str]:
    """The project modules that source ``text`` of module ``name`` imports (absolute and relative,
    at any depth of the file)."""
    package = name if is_package else name.rpartition(".")[0]
    out = set()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                target = f"{base}.{node.module}" if node.module else base
            else:
                target = node.module or ""
            out.add(target)
            out |= {f"{target}.{a.name}" for a in node.names}  # "from pkg import module"
    return {m for m in out if m.split(".")[0] in ("proofs_check", "verify") and unit_of(m) in RANK}


SOURCES = sorted(p for pkg in ("proofs_check", "verify") for p in (ROOT / pkg).rglob("*.py"))
EDGES = {module_name(p): project_imports(p.read_text(encoding="utf-8"), module_name(p), is_package=p.name == "__init__.py")
         for p in SOURCES}


def test_every_unit_has_a_layer() -> None:
    units = {unit_of(m) for m in EDGES}
    missing = sorted(u for u in units if u not in RANK and u != "proofs_check")
    assert not missing, f"modules outside every layer (add them to LAYERS): {missing}"


@pytest.mark.parametrize("module", sorted(EDGES))
def test_imports_run_downward(module: str) -> None:
    if unit_of(module) not in RANK:  # proofs_check/__init__.py: the public API, re-exports lazily
        pytest.skip("the package's __init__ re-exports the public API from every layer (lazily)")
    mine = RANK[unit_of(module)]
    upward = sorted(m for m in EDGES[module] if RANK[unit_of(m)] > mine)
    assert not upward, f"{module} (layer {mine}) imports a layer above it: {upward}"


def test_no_circle_between_units() -> None:
    graph: dict[str, set[str]] = {}
    for module, targets in EDGES.items():
        if unit_of(module) in RANK:
            graph.setdefault(unit_of(module), set()).update(unit_of(t) for t in targets if unit_of(t) != unit_of(module))
    state: dict[str, int] = {}

    def visit(u: str, path: list[str]) -> None:
        state[u] = 1
        for v in sorted(graph.get(u, ())):
            if state.get(v) == 1:
                raise AssertionError("import circle: " + " -> ".join(path + [u, v]))
            if v not in state:
                visit(v, path + [u])
        state[u] = 2

    for u in sorted(graph):
        if u not in state:
            visit(u, [])


@pytest.mark.parametrize(("module", "text"), [
    ("proofs_check.checks.numeric.bound", "from proofs_check.claims.registry import Claim\n"),
    ("proofs_check.model", "def f():\n    from proofs_check.dynamics import simulate\n"),
    ("proofs_check.results", "from . import model\n"),
    ("proofs_check.dynamics.gait", "import verify.cli\n"),
])
def test_an_upward_import_is_seen(module: str, text: str) -> None:
    """The rule can fail: each of these imports runs against the direction."""
    mine = RANK[unit_of(module)]
    assert any(RANK[unit_of(m)] > mine for m in project_imports(text, module))
