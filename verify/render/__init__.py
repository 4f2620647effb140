"""Rendering: pure functions from results to text, one writer per format, no computation, no I/O.

- :mod:`.outline`: what a report shows and in which order, and the one float format;
- :mod:`.claims_report` and :mod:`.model_report`: each walks its document once against a writer;
- :mod:`.markdown`, :mod:`.latex`: the writers of REPORT.md and report.tex;
- :mod:`.text`: the terminal output of ``verify`` (tables, model, cycle, demos, explore);
- :mod:`.jsonout`: reports/claims.json;
- :mod:`.tex`: the LaTeX that results carry (macros, classification) and whether it typesets.

Only :mod:`verify.cli` and :mod:`verify.output` write what these return to files.
"""
