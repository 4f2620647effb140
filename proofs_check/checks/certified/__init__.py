"""Certified checks (ball arithmetic, python-flint/Arb), one module per paper section.

Sections: massera and resonance (4), bound (5), viscous (6), stiff (7); :mod:`.common` holds the
certified gait of Example ex:linear that several of them use.
"""
