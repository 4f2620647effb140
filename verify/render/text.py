"""What ``verify`` prints on a terminal: the claims table, a model, its cycle, a certificate, demos.

Pure functions of results (or of their JSON dicts) to text; :mod:`verify.cli` prints them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from proofs_check.results import ClaimResult, Status

if TYPE_CHECKING:
    from proofs_check.dynamics.gait import CycleSummary
    from proofs_check.prediction import Prediction
    from verify.report import DemoResult

#: rows of ``verify simulate`` carry 10 significant digits: enough to restart a run, short enough to read
SAMPLE_FORMAT = "{:.10g}"


def format_table(results: list[ClaimResult]) -> str:
    """The stdout table: id, verdict with its strength ("holds - proof"), methods, one-line evidence;
    the gaps a claim is conditional on and its undecided checks follow its row."""
    rows = [("claim", "verdict", "methods", "evidence")]
    notes: dict[int, list[str]] = {}
    for r in results:
        methods = ",".join(dict.fromkeys(c.method.value for c in r.checks)) or "-"
        evidence = r.reason if r.status is not Status.HOLDS else (r.checks[0].evidence if r.checks else "")
        verdict = r.status.value + (f" - {r.strength.value}" if r.strength else "")
        rows.append((r.id, verdict, methods, _one_line(evidence, 90)))
        extra = []
        if r.statement != "paper":
            extra.append(f"judged: {r.statement}")
        if r.conditional_on:
            extra.append("conditional on " + ", ".join(r.conditional_on) + " (a gap or a major misprint)")
        if r.undecided:
            extra.append("undecided: " + ", ".join(r.undecided))
        if extra:
            notes[len(rows) - 1] = extra
    widths = [max(len(row[i]) for row in rows) for i in range(3)]
    lines = []
    for k, (a, b, c, d) in enumerate(rows):
        lines.append(f"{a:<{widths[0]}}  {b:<{widths[1]}}  {c:<{widths[2]}}  {d}".rstrip())
        lines += [f"{'':<{widths[0]}}  {x}" for x in notes.get(k, [])]
    lines.insert(1, "-" * min(120, sum(widths) + 6 + 20))
    counts: dict[str, int] = {}
    for r in results:
        counts[r.status.value] = counts.get(r.status.value, 0) + 1
    lines.append("")
    lines.append(", ".join(f"{n} {s}" for s, n in sorted(counts.items())))
    return "\n".join(lines)


def format_findings(results: list[ClaimResult]) -> str:
    """What a terminal shows first after a run: the counts sentence and one line per finding
    (severity, finding, where in the paper, verdict), worst first, as in REPORT.md's first table."""
    from proofs_check.paper.findings import summarize
    from verify.render.outline import counts_sentence

    found = summarize(results)
    lines = [counts_sentence(results, found)]
    if not found:
        return lines[0]
    rows = [(f.severity, f.claims[0] if len(f.claims) == 1 else f"{f.id} chain: {f.claims[0]} ... {f.claims[-1]} "
             f"({len(f.claims)} claims)", f.verdict, _clip(f.where, "; ", 40) or "-") for f in found]
    widths = [max(len(r[i]) for r in rows) for i in range(3)]
    lines += ["", "findings (worst first; details in reports/REPORT.md):"]
    lines += [f"  {a:<{widths[0]}}  {b:<{widths[1]}}  {c:<{widths[2]}}  {d}".rstrip() for a, b, c, d in rows]
    return "\n".join(lines)


def _clip(text: str, sep: str, limit: int) -> str:
    """The items of ``text`` (separated by ``sep``) that fit in ``limit`` characters, then ", ..."
    when some were left out: never cut inside an item."""
    items, out = text.split(sep), []
    for item in items:
        if out and len(sep.join(out + [item])) > limit:
            return sep.join(out) + sep + "..."
        out.append(item)
    return sep.join(out)


def _one_line(text: str, limit: int) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def format_model(info: dict[str, Any], prediction: Prediction | None = None) -> str:
    """Human-readable ``verify model`` output: the model's data from ``info`` (its JSON), then, with a
    ``prediction``, the hypotheses, the theorems and the cycle."""
    lines = [f"model {info['name']}: n = {info['n']} blocks, period T = {info['period']}"]
    if info["description"]:
        lines.append(f"  {info['description']}")
    lines += [f"  masses        {info['masses']}", f"  stiffness     {info['stiffness']}",
              f"  rest lengths  {info['rest_lengths']}", f"  friction      {info['friction']}"]
    if "reduced_system" in info:
        lines.append("reduced system (eq:reduced):")
        lines += [f"  d{s}/dt = {e}" for s, e in info["reduced_system"].items()]
    if prediction is not None:
        lines.append("hypotheses:")
        for v in prediction.hypotheses.verdicts:
            lines.append(f"  {v.id:<24} {v.status.value:<13} {_one_line(v.evidence, 80)}")
        lines.append("theorems (applies / confirmed numerically):")
        for th in prediction.theorems:
            confirmed = {True: "confirmed", False: "NOT confirmed", None: "-"}[th.confirmed]
            lines.append(f"  {th.id:<24} {th.applies:<13} {confirmed:<14} {_one_line(th.predicts, 60)}")
            if th.proof_gap:
                lines.append(f"  {'':<24} note: {_one_line(th.proof_gap, 100)}")
        lines.append(format_cycle(prediction.cycle))
    return "\n".join(lines)


def _fmt(x: float | None) -> str:
    return "-" if x is None else f"{x:.12g}"


def format_cycle(cycle: CycleSummary) -> str:
    """Human-readable lines of a :class:`~proofs_check.dynamics.gait.CycleSummary`."""
    if not cycle.found:
        return f"no limit cycle found: {cycle.reason or 'unknown reason'}"
    assert cycle.state0 is not None
    lines = [f"limit cycle ({cycle.method}, {cycle.iterations} iterations, residual {_fmt(cycle.residual)}, "
             f"error estimate {_fmt(cycle.error_estimate)})",
             f"  z*(0)            {[round(x, 10) for x in cycle.state0.z]}",
             f"  v*(0)            {[round(x, 10) for x in cycle.state0.v]}",
             f"  spectral radius  {_fmt(cycle.spectral_radius)}",
             f"  geometric phase  {_fmt(cycle.geometric_phase)} per period",
             f"  mean velocity    {_fmt(cycle.mean_velocity)}"]
    mult = cycle.floquet_multipliers
    if mult:
        shown = ", ".join(f"{z:.6g}" for z in mult[:8])
        lines.append(f"  multipliers      {shown}{' ...' if len(mult) > 8 else ''}")
    if cycle.floquet_note:
        lines.append(f"  note             {cycle.floquet_note}")
    lines += [f"  warning          {w}" for w in cycle.warnings if w not in cycle.floquet_note]
    return "\n".join(lines)


def format_certificate(model_name: str, cert: dict[str, Any]) -> str:
    """Human-readable ``verify certify`` output from a certificate's ``to_dict()``."""
    def ball(b: dict[str, float]) -> str:
        return f"{b['mid']:.15g} +- {b['rad']:.2e}"

    return "\n".join([f"certified gait of {model_name} (ball arithmetic, python-flint/Arb)",
                      f"  spectral radius <= {ball(cert['spectral_radius'])}",
                      f"  geometric phase    {ball(cert['geometric_phase'])}",
                      f"  mean velocity      {ball(cert['mean_velocity'])}",
                      f"  det Phi(T)         {ball(cert['det_monodromy'])}"])


def format_samples(names: list[str], t: Any, y: Any, sep: str) -> str:
    """``verify simulate``'s table: a header ``t`` + ``names``, then one row per time, ``sep``-separated.

    ``t`` shape (K,), ``y`` shape (len(names), K).
    """
    rows = [sep.join(["t", *names])]
    for j in range(len(t)):
        rows.append(sep.join(SAMPLE_FORMAT.format(v) for v in [t[j], *y[:, j]]))
    return "\n".join(rows)


def format_demo(result: DemoResult) -> str:
    """Plain text of a demo's result for stdout: title, section, explanation, files written."""
    files = []
    for f in result.figures:
        # a FigureRef (two files by its stem) or a path; duck-typed, so that the terminal output does not
        # import the report data (and with it the paper registry) on the way of `verify cycle`
        files.extend([f.stem + ".png", f.stem + ".pdf"] if hasattr(f, "caption") else [f.name])
    return (f"{result.title}\n({result.section})\n\n{result.explanation}\n\nfigures: " + ", ".join(files) + "\n")


def format_explore(result: Any) -> str:
    """Plain text of an :class:`proofs_check.explore.ExploreResult`: one line per law, then the conclusion."""
    head = (f"{'law f(v)':<46} {'class':<10} {'slope':>9} {'last peak':>10} {'cycle amp':>10} "
            f"{'HB pred':>9} {'2kA/(mu w)':>10} {'rms<=bnd':>8} {'rho':>7}")
    rows = [f"resonant forcing L_1 = {result.amplitude:g} cos(sqrt(2k) t), k = {result.k:g}, n = 2; "
            f"{len(result.outcomes)} laws, seed {result.seed}", head]
    for o in result.outcomes:
        amp = f"{o.cycle_amplitude:10.4f}" if o.cycle_amplitude is not None else f"{'-':>10}"
        rho = f"{o.spectral_radius:7.4f}" if o.spectral_radius is not None else f"{'-':>7}"
        held = {True: "yes", False: "NO", None: "-"}[o.rms_bound_held]
        rows.append(f"{o.law.label():<46} {o.classification:<10} {o.growth.slope:9.2e} {o.growth.last_peak:10.4f} "
                    f"{amp} {o.predicted_harmonic:9.4f} {o.predicted_linear:10.4f} {held:>8} {rho}")
    rows += ["", result.conclusion, "", "theory: " + result.theory]
    return "\n".join(rows) + "\n"


def format_statements(data: list[dict]) -> str:
    """``verify statements``: each claim's parts, printed (and corrected where it is a misprint)."""
    lines = []
    for claim in data:
        lines.append(f"{claim['id']}  {claim['title']}")
        for part in claim["parts"]:
            symbols = ", ".join(part["symbols"]) or "-"
            lines.append(f"  {part['name']:<14} printed   {part['printed']}   (in {symbols}; paper line {part['line']})")
            if "corrected" in part:
                lines.append(f"  {'':<14} corrected {part['corrected']}")
    return "\n".join(lines)
