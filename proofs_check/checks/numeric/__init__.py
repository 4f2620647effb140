"""Numeric checks (floating point, stated tolerances), one module per paper section.

Paper sections: model (Section 2), relative (3), massera and resonance (4), bound (5), viscous (6);
:mod:`.cycles` holds what several of them share.
"""
