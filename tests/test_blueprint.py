"""The blueprint (verify.render.blueprint): the graph as data, its drawing, the page in a real browser.

The graph tests use hand-made results (tests/sample_report.py, with strengths and ``conditional_on``
set here) and the registry itself (every claim a node, every ``uses`` an edge); the layout tests run
Graphviz's ``dot``; the browser test opens the page of the shipped reports/claims.json in headless
Chromium (Debian's, driven by Playwright) with every network request aborted.
"""

from __future__ import annotations

import dataclasses
import html
import json
import re
import shutil
from pathlib import Path

import pytest
from sample_report import sample_report

from proofs_check.hypotheses.model import HypothesesReport, HypothesisVerdict
from proofs_check.prediction import TheoremPrediction
from proofs_check.results import ClaimResult, Kind, Method, Status, Strength
from verify import graphviz as gv
from verify.render import blueprint as bp
from verify.report import Report

ROOT = Path(__file__).resolve().parents[1]
CLAIMS_JSON = ROOT / "reports" / "claims.json"

needs_dot = pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz's dot is not installed (apt-get install graphviz)")


def graded_report() -> Report:
    """The sample report with a strength on every decided claim, one claim conditional on the gap,
    and one claim using another (so that a finding affects something downstream)."""
    base = sample_report()
    strengths = [Strength.PROOF, Strength.FINITE, Strength.INSTANCE, Strength.EVIDENCE]
    results = []
    for i, c in enumerate(base.results):
        strength = None if c.status is Status.UNDETERMINED else strengths[i % len(strengths)]
        results.append(dataclasses.replace(c, strength=strength))
    gap = next(c for c in results if c.status is Status.GAP)
    last = results[-1]
    results[-1] = dataclasses.replace(last, uses=(*last.uses, gap.id), conditional_on=(gap.id,))
    return dataclasses.replace(base, results=tuple(results))


def registry_report() -> Report:
    """Every claim of the registry with its ``uses`` and place, undetermined (no check is run)."""
    from proofs_check import claims

    results = tuple(ClaimResult(id=c.id, kind=c.kind, section=c.section, title=c.title, printed=c.printed, checks=(),
                                status=Status.UNDETERMINED, uses=c.uses) for c in claims.all_claims())
    return Report(title="registry", results=results)


def shipped_report() -> Report:
    data = json.loads(CLAIMS_JSON.read_text(encoding="utf-8"))
    return Report(title="shipped", results=tuple(ClaimResult.from_dict(c) for c in data["claims"]))


# ------------------------------------------------------------------ the graph as data


def test_every_registry_claim_is_a_node_and_every_use_an_edge() -> None:
    from proofs_check import claims

    report = registry_report()
    graph = bp.blueprint(report)
    ids = [c.id for c in claims.all_claims()]
    assert [n.id for n in graph.nodes] == ids, "one node per claim, in the paper's order"
    expected = {(u, c.id) for c in claims.all_claims() for u in c.uses if u in set(ids) and u != c.id}
    assert {(e.used, e.user) for e in graph.edges} == expected
    assert len(graph.edges) == len(expected), "each use is one edge"
    assert graph.sections == tuple(dict.fromkeys(c.section for c in claims.all_claims()))
    source = bp.to_dot(graph)
    for n in graph.nodes:
        assert f'id="{n.key}"' in source


def test_uses_outside_the_report_have_no_edge_and_used_by_is_the_reverse() -> None:
    report = graded_report()
    graph = bp.blueprint(report)
    ids = {c.id for c in report.results}
    for c in report.results:
        node = graph.node(c.id)
        assert node.uses == tuple(u for u in dict.fromkeys(c.uses) if u in ids)
        for u in node.uses:
            assert c.id in graph.node(u).used_by
    assert all(e.used in ids and e.user in ids for e in graph.edges)
    assert len({e.key for e in graph.edges}) == len(graph.edges), "edge ids are unique"


def test_findings_and_what_rests_on_them_are_affected() -> None:
    graph = bp.blueprint(graded_report())
    by_id = {n.id: n for n in graph.nodes}
    for n in graph.nodes:
        rests_on_a_finding = any(by_id[u].affected for u in n.uses)
        assert n.affected == (n.status is not Status.HOLDS or rests_on_a_finding), n.id
    assert any(n.affected and n.status is Status.HOLDS for n in graph.nodes) or \
        all(n.status is not Status.HOLDS for n in graph.nodes if n.uses)


@pytest.mark.parametrize("status", list(Status))
@pytest.mark.parametrize("strength", [*Strength, None])
def test_colour_by_verdict_and_fill_by_strength(status: Status, strength: Strength | None) -> None:
    style = bp.node_style(Kind.LEMMA, status, bp.STRENGTH_FILL[strength])
    border, tint = bp.VERDICT_COLOURS[status]
    assert style["color"] == border
    fill = bp.STRENGTH_FILL[strength]
    expected = {"solid": tint, "gradient": f"{tint}:#ffffff", "ring": f"#ffffff:{tint}", "none": "#ffffff"}[fill]
    assert style["fillcolor"] == expected
    assert ("dashed" in style["style"]) == (fill == "none")


def test_each_verdict_colour_and_strength_fill_and_kind_shape_is_distinct() -> None:
    assert set(bp.VERDICT_COLOURS) == set(Status)
    assert len({b for b, _ in bp.VERDICT_COLOURS.values()}) == len(Status)
    assert len({bp.STRENGTH_FILL[s] for s in Strength}) == len(Strength)
    looks = {(bp.SHAPES[k], "rounded" in bp.node_style(k, Status.HOLDS, "solid")["style"]) for k in Kind}
    assert len(looks) == len(Kind), "a kind's shape tells it apart"


def test_the_dot_source_draws_each_claim_as_its_verdict_strength_and_kind_say() -> None:
    report = graded_report()
    source = bp.to_dot(bp.blueprint(report))
    for c in report.results:
        line = next(ln for ln in source.splitlines() if ln.strip().startswith(f'"{c.id}" ['))
        border, _ = bp.VERDICT_COLOURS[c.status]
        assert f'color="{border}"' in line and f'shape="{bp.SHAPES[c.kind]}"' in line
        strength = c.strength.value if c.strength else "none"
        assert f"status-{c.status.value} strength-{strength} kind-{c.kind.value}" in line
        assert (bp.CONDITIONAL_MARK in line) == bool(c.conditional_on), c.id


def test_statement_segments_tell_math_from_text() -> None:
    assert bp.segments("") == []
    assert bp.segments(r"\norm{v} \leq 1") == [["display", r"{\left\lVert v\right\rVert} \leq 1"]]
    pieces = bp.segments(r"Assume \eqref{eq:xyz}: then $\Ash > 0$ holds.")
    assert pieces == [["text", "Assume (eq:xyz): then "], ["math", r"{{{\mathbb{A}}_\mathrm{sh}}}> 0"],
                      ["text", " holds."]]
    assert bp.segments("the solution grows without bound") == [["text", "the solution grows without bound"]]


# ------------------------------------------------------------------ layout and files


@needs_dot
def test_page_figure_and_layout_are_deterministic() -> None:
    report = graded_report()
    assert gv.render_page(report) == gv.render_page(report)
    assert gv.render_figure_svg(report) == gv.render_figure_svg(report)
    assert gv.render_figure_pdf(report) == gv.render_figure_pdf(report)
    source = bp.to_dot(bp.blueprint(report))
    assert gv.layout_svg(source) == gv.layout_svg(source), "dot's SVG is stable"
    assert source == bp.to_dot(bp.blueprint(graded_report()))


@needs_dot
def test_the_page_is_self_contained() -> None:
    page = gv.render_page(graded_report())
    assert "<link" not in page and not re.search(r"<script[^>]*\bsrc=", page)
    styles = "".join(re.findall(r"<style>(.*?)</style>", page, flags=re.S))
    assert "@font-face" in styles and not re.search(r"url\((?!data:)", styles), "every font is inline"
    assert not re.search(r"""(?:src|href)=["']?(?:https?:)?//""", page)
    assert "Content-Security-Policy" in page and "default-src 'none'" in page
    assert "Generated by graphviz" not in page and "<?xml" not in page
    decoded = html.unescape(page)  # dot writes "-" in ids as &#45;
    for c in graded_report().results:
        assert f'id="{bp.blueprint(graded_report()).node(c.id).key}"' in decoded


@needs_dot
def test_the_figure_has_a_legend_and_the_pdf_no_clock(tmp_path: Path) -> None:
    pdf, svg = gv.write_blueprint_figures(graded_report(), tmp_path / "figures")
    assert (pdf.name, svg.name) == ("blueprint.pdf", "blueprint.svg")
    data = pdf.read_bytes()
    assert data.startswith(b"%PDF") and b"/CreationDate (D:19800101000000Z)" in data
    text = svg.read_text(encoding="utf-8")
    assert text.startswith("<?xml") and 'id="legend"' in text
    page = gv.write_blueprint(graded_report(), tmp_path)
    assert page == tmp_path / "blueprint.html" and page.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")


@needs_dot
def test_verify_writes_the_page_beside_the_reports(tmp_path: Path) -> None:
    from proofs_check.config import RunConfig
    from verify import output

    written = output.write_reports(list(graded_report().results), RunConfig(), ["all"], out=tmp_path, figures=False)
    assert tmp_path / "blueprint.html" in written
    assert (tmp_path / "blueprint.html").read_text(encoding="utf-8").startswith("<!DOCTYPE html>")


def test_without_graphviz_the_reports_are_written_without_the_blueprint(tmp_path: Path,
                                                                        monkeypatch: pytest.MonkeyPatch) -> None:
    """A user's machine without dot: REPORT.md and the rest are written, no blueprint and no link to one."""
    from proofs_check.config import RunConfig
    from verify import output

    real = shutil.which
    monkeypatch.setattr(output.shutil, "which", lambda name: None if name == "dot" else real(name))
    written = output.write_reports(list(graded_report().results), RunConfig(), ["all"], out=tmp_path, figures=False)
    assert tmp_path / "REPORT.md" in written and not (tmp_path / "blueprint.html").exists()
    assert "blueprint.html" not in (tmp_path / "REPORT.md").read_text(encoding="utf-8")


def _verdict(hid: str, status: Status) -> HypothesisVerdict:
    witness = {"t": 0.0} if status is Status.FAILS else {}
    return HypothesisVerdict(id=hid, status=status, method=Method.SYMBOLIC, scope="this model", evidence="made up",
                             witness=witness)


def _theorem(tid: str, applies: str, needs: dict[str, Status], confirmed: bool | None,
             proof_gap: str | None = None) -> TheoremPrediction:
    return TheoremPrediction(id=tid, applies=applies, needs=tuple(needs),
                             missing=tuple(h for h, s in needs.items() if s is not Status.HOLDS),
                             statuses={h: s.value for h, s in needs.items()}, predicts="a cycle", observed=confirmed,
                             observed_evidence="", confirmed=confirmed, evidence="", proof_gap=proof_gap)


def _ids(kind: Kind, count: int) -> list[str]:
    """The first ``count`` statement ids of ``kind`` (taken from the paper, so that this file names no
    claim: the README's table lists the tests that name a claim, and these do not test one)."""
    from proofs_check import paper

    return [s.id for s in paper.statements() if s.kind is kind][:count]


def model_inputs() -> tuple[HypothesesReport, tuple[TheoremPrediction, ...]]:
    h1, h2, h3 = _ids(Kind.HYPOTHESIS, 3)
    t1, t2, t3 = _ids(Kind.THEOREM, 3)
    (p1,) = _ids(Kind.PROPOSITION, 1)
    hyps = HypothesesReport(model="m", n=2, verdicts=(_verdict(h1, Status.HOLDS), _verdict(h2, Status.FAILS),
                                                      _verdict(h3, Status.UNDETERMINED)))
    theorems = (_theorem(t1, "yes", {h1: Status.HOLDS}, True),
                _theorem(t2, "no", {h1: Status.HOLDS, h2: Status.FAILS}, None),
                _theorem(t3, "undetermined", {h3: Status.UNDETERMINED}, None, proof_gap="a gap"),
                _theorem(p1, "yes", {"global Lipschitz": Status.HOLDS}, False))
    return hyps, theorems


def test_the_model_graph_colours_results_by_what_the_model_shows() -> None:
    h1, h2, h3 = _ids(Kind.HYPOTHESIS, 3)
    t1, t2, t3 = _ids(Kind.THEOREM, 3)
    (p1,) = _ids(Kind.PROPOSITION, 1)
    nodes, edges = bp.model_blueprint(*model_inputs())
    status = {n.id: n.status for n in nodes}
    assert status == {h1: Status.HOLDS, h2: Status.FAILS, h3: Status.UNDETERMINED, "global Lipschitz": Status.HOLDS,
                      t1: Status.HOLDS, t2: None, t3: Status.UNDETERMINED, p1: Status.FAILS}
    assert edges == ((h1, t1), (h1, t2), (h2, t2), (h3, t3), ("global Lipschitz", p1))
    label = {n.id: n.label for n in nodes}
    assert bp.CONDITIONAL_MARK in label[t3] and bp.CONDITIONAL_MARK not in label[t1]
    kinds = {n.id: n.kind for n in nodes}
    assert kinds[p1] is Kind.PROPOSITION and kinds[h1] is Kind.HYPOTHESIS and kinds["global Lipschitz"] is None
    source = bp.model_to_dot(*model_inputs())
    line = next(ln for ln in source.splitlines() if ln.strip().startswith(f'"{t2}" ['))
    assert "dashed" in line, "a result that does not apply is dashed"


@needs_dot
def test_the_model_graph_is_written_as_pdf_svg_and_png(tmp_path: Path) -> None:
    pdf, svg, png = gv.write_model_blueprint_figures(*model_inputs(), tmp_path)
    assert pdf.read_bytes().startswith(b"%PDF") and _ids(Kind.THEOREM, 1)[0] in svg.read_text(encoding="utf-8")
    assert png.read_bytes().startswith(b"\x89PNG")
    again = gv.write_model_blueprint_figures(*model_inputs(), tmp_path / "again")
    assert [p.read_bytes() for p in again] == [pdf.read_bytes(), svg.read_bytes(), png.read_bytes()]


# ------------------------------------------------------------------ in a real browser


@pytest.fixture(scope="module")
def browser_page(tmp_path_factory: pytest.TempPathFactory):
    """The shipped report's blueprint.html open in headless Chromium, every network request aborted;
    yields (page, report, console errors, requests other than the page's own file)."""
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        pytest.skip("chromium is not installed (apt-get install chromium)")
    if shutil.which("dot") is None:
        pytest.skip("Graphviz's dot is not installed (apt-get install graphviz)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed (pip install playwright)")
    report = shipped_report()
    path = gv.write_blueprint(report, tmp_path_factory.mktemp("blueprint"))
    url = path.as_uri()
    errors: list[str] = []
    requests: list[str] = []

    def route(r) -> None:
        if r.request.url == url:
            r.continue_()
        else:
            requests.append(r.request.url)
            r.abort()

    with sync_api.sync_playwright() as p:
        # --no-sandbox: CI runs as root, where Chromium's sandbox refuses to start
        browser = p.chromium.launch(executable_path=chromium, args=["--no-sandbox"])
        context = browser.new_context(viewport={"width": 1400, "height": 900}, offline=True)
        context.route("**/*", route)
        page = context.new_page()
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("requestfailed", lambda r: requests.append(r.url) if r.url != url else None)
        page.goto(url)
        page.wait_for_load_state("load")
        yield page, report, errors, requests
        context.close()
        browser.close()


def test_in_the_browser_every_claim_has_a_node(browser_page) -> None:
    page, report, errors, requests = browser_page
    graph = bp.blueprint(report)
    shown = page.eval_on_selector_all("#graph svg g.bp-node", "gs => gs.map(g => g.getAttribute('data-claim'))")
    assert sorted(shown) == sorted(n.id for n in graph.nodes), "each claim's node, wired by the script"
    assert page.locator("#graph svg g.bp-edge").count() == len(graph.edges)
    assert not errors and not requests


def test_in_the_browser_a_misprint_shows_its_corrected_statement(browser_page) -> None:
    page, report, errors, requests = browser_page
    misprint = next(c for c in report.results if c.status is Status.MISPRINT and c.corrected)
    key = bp.blueprint(report).node(misprint.id).key
    page.click(f"#{key}")
    assert page.locator("#panel .claim-id").inner_text() == misprint.id
    assert page.locator("#panel .corrected-source pre").text_content() == misprint.corrected
    corrected = page.locator("#panel .statement.corrected")
    assert corrected.locator(".katex").count() >= 1, "the corrected statement is typeset"
    assert "misprint" in page.locator("#panel .verdict-line").inner_text()
    used = page.locator("#panel a.claim-link").all_inner_texts()
    assert set(misprint.uses) <= set(used)
    assert not errors and not requests


def test_in_the_browser_every_statement_typesets(browser_page) -> None:
    page, report, errors, requests = browser_page
    failed = page.evaluate("""() => {
        const bad = [];
        document.querySelectorAll('#graph svg g.bp-node').forEach(g => {
            g.dispatchEvent(new MouseEvent('click', {bubbles: true}));
            if (document.querySelector('#panel .katex-error')) bad.push(g.getAttribute('data-claim'));
        });
        return bad;
    }""")
    assert failed == [], f"KaTeX could not typeset the statements of {failed}"
    assert not errors and not requests


def test_in_the_browser_the_findings_filter_keeps_the_findings_and_what_they_affect(browser_page) -> None:
    page, report, errors, requests = browser_page
    graph = bp.blueprint(report)
    page.check("#findings-filter")
    try:
        for n in graph.nodes:
            assert page.locator(f"#{n.key}").is_visible() == n.affected, n.id
        hidden_edges = page.locator("#graph svg g.bp-edge.bp-filtered").count()
        assert hidden_edges == sum(1 for e in graph.edges if not (graph.node(e.used).affected and graph.node(e.user).affected))
    finally:
        page.uncheck("#findings-filter")
    assert all(page.locator(f"#{n.key}").is_visible() for n in graph.nodes[:5])
    assert not errors and not requests
