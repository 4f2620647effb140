"""Property checks (hypothesis-drawn models, recorded seed), one module per paper section.

Paper sections: model (Section 2 and the appendix), massera (4), bound (5), viscous (6), stiff (7);
:mod:`.runner` runs a property and turns the run into a Verdict.
"""
