"""The LaTeX inside results, shared by the Markdown and LaTeX writers.

- :mod:`.source`: the paper's macros, telling prose from math, neutralising references;
- :mod:`.check`: whether a field can be typeset on its own (so one garbled field never breaks the PDF).
"""
