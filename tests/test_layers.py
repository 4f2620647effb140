"""Imports run one way: the bottom (results, config, errors, symbols), the concepts, the checks, the
claims registry, and ``verify`` on top. A module may import its own layer and the layers below it,
never one above, and the units of one layer import each other without a circle.

Every ``import`` is read from the source (also those inside functions), so a lazy import against the
direction fails as an eager one would.
"""

from __future__ import annotations

import ast
import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]

#: the layers, bottom first: each entry is a unit, the first two dotted parts of a module's name
LAYERS: tuple[tuple[str, ...], ...] = (
    ("proofs_check.results", "proofs_check.config", "proofs_check.errors", "proofs_check.symbols", "proofs_check.prose",
     "proofs_check.witnesses", "proofs_check.recheck",
     "proofs_check.parallel"),
    ("proofs_check.expressions", "proofs_check.friction", "proofs_check.model"),
    ("proofs_check.modelfile", "proofs_check.examples", "proofs_check.strategies", "proofs_check.paper"),
    ("proofs_check.dynamics", "proofs_check.certified", "proofs_check.hypotheses"),
    ("proofs_check.prediction", "proofs_check.explore", "proofs_check.sweep", "proofs_check.description",
     "proofs_check.demos", "proofs_check.certificate", "proofs_check.family_continuation"),
    ("proofs_check.checks",),
    ("proofs_check.claims",),
    ("verify",),
)
RANK = {unit: rank for rank, units in enumerate(LAYERS) for unit in units}


def unit_of(module: str) -> str:
    """``proofs_check.checks.numeric.s5_bound`` -> ``proofs_check.checks``; ``verify.render.x`` -> ``verify``."""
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
    ("proofs_check.checks.numeric.s5_bound", "from proofs_check.claims.registry import Claim\n"),
    ("proofs_check.model", "def f():\n    from proofs_check.dynamics import simulate\n"),
    ("proofs_check.results", "from . import model\n"),
    ("proofs_check.dynamics.gait", "import verify.cli\n"),
])
def test_an_upward_import_is_seen(module: str, text: str) -> None:
    """The rule can fail: each of these imports runs against the direction."""
    mine = RANK[unit_of(module)]
    assert any(RANK[unit_of(m)] > mine for m in project_imports(text, module))


#: the layers of the front end, bottom first (units: the first two dotted parts): the data the renderers
#: read and the safe writer; the pure renderers; the drawing and the programs (dot, pdflatex) with what
#: they write; the orchestration and the report files; the command line
VERIFY_LAYERS: tuple[tuple[str, ...], ...] = (
    ("verify.files", "verify.report"),
    ("verify.render",),
    ("verify.figures", "verify.animation", "verify.sweep_figures", "verify.continuation_figures",
     "verify.model_figures", "verify.paper_figures", "verify.demos", "verify.graphviz", "verify.pdf",
     "verify.paperindex"),
    ("verify.run", "verify.output", "verify.docs"),
    ("verify.cli", "verify.__main__"),
)
VERIFY_RANK = {unit: rank for rank, units in enumerate(VERIFY_LAYERS) for unit in units}


def verify_unit(module: str) -> str:
    """``verify.render.blueprint`` -> ``verify.render``; the package ``verify`` itself is no unit."""
    return ".".join(module.split(".")[:2])


def verify_upward(module: str, targets: set[str]) -> list[str]:
    mine = VERIFY_RANK[verify_unit(module)]
    return sorted(t for t in targets if t.startswith("verify.") and VERIFY_RANK[verify_unit(t)] > mine)


def test_every_front_end_module_has_a_layer() -> None:
    units = {verify_unit(m) for m in EDGES if m.startswith("verify.")}
    assert not sorted(units - set(VERIFY_RANK)), f"front-end modules outside VERIFY_LAYERS: {sorted(units - set(VERIFY_RANK))}"


@pytest.mark.parametrize("module", sorted(m for m in EDGES if m.startswith("verify.")))
def test_front_end_imports_run_downward(module: str) -> None:
    upward = verify_upward(module, EDGES[module])
    assert not upward, f"{module} (front-end layer {VERIFY_RANK[verify_unit(module)]}) imports a layer above it: {upward}"


@pytest.mark.parametrize(("module", "text"), [
    ("verify.render.markdown", "from verify.output import write_reports\n"),
    ("verify.files", "def f():\n    import verify.figures\n"),
    ("verify.render.text", "from verify.demos import run_demo\n"),
    ("verify.output", "from verify.cli import main\n"),
])
def test_an_upward_front_end_import_is_seen(module: str, text: str) -> None:
    assert verify_upward(module, project_imports(text, module))


#: engine calls the front end must not make: it draws and formats what proofs_check computed
ENGINE_CALLS = ("find_cycle", "period_map", "check_hypotheses", "floquet", "continue_branch", "certify",
                "krawczyk_periodic_orbit")


def engine_calls(text: str) -> list[str]:
    """The names of ENGINE_CALLS that ``text`` calls (as a bare name or an attribute)."""
    out = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Call):
            fn = node.func
            name = fn.id if isinstance(fn, ast.Name) else fn.attr if isinstance(fn, ast.Attribute) else ""
            if name in ENGINE_CALLS:
                out.append(name)
    return out


def test_the_front_end_computes_nothing() -> None:
    found = {module_name(p): engine_calls(p.read_text(encoding="utf-8")) for p in SOURCES
             if module_name(p).startswith("verify")}
    assert not {m: c for m, c in found.items() if c}, found


def test_an_engine_call_is_seen() -> None:
    assert engine_calls("from x import find_cycle\norbit = find_cycle(model)\nfl = dyn.floquet(model, orbit)\n") == \
        ["find_cycle", "floquet"]


def _docstring_layers() -> list[set[str]]:
    """The numbered layers of proofs_check/__init__.py's docstring, as sets of unit names."""
    import re

    doc = (ROOT / "proofs_check" / "__init__.py").read_text(encoding="utf-8").split('"""')[1]
    items = re.findall(r"^(\d)\. (.*?)(?=^\d\. |^\S|\Z)", doc, flags=re.M | re.S)
    return [set(re.findall(r"``(\w+)``", body.split(":")[0])) for _, body in items]


def test_the_package_docstring_lists_the_layers() -> None:
    layers = [{u.split(".")[1] for u in units} for units in LAYERS if units != ("verify",)]
    assert _docstring_layers() == layers


def test_the_readme_layout_names_every_unit() -> None:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    layout = readme[readme.index("proofs_check/               the mathematics"):readme.index("tests/    ")]
    names = {u.split(".")[1] for units in LAYERS for u in units if u != "verify"}
    names |= {u.split(".")[1] for units in VERIFY_LAYERS for u in units}
    missing = sorted(n for n in names if not re.search(rf"(?<![\w/]){re.escape(n)}(\.py|/)", layout))
    assert not missing, f"units of LAYERS the README's layout does not name: {missing}"

