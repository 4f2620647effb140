"""The LaTeX that results carry, as data: the paper's macros, and telling prose from math.

A field of a result is one of three things (:func:`classify`):

- ``"math"``: a formula without delimiters (``sympy.latex`` output, or a displayed equation of the
  paper quoted without its environment);
- ``"latex"``: LaTeX text with inline math, ``$...$`` at brace depth 0 (a sentence of the paper);
- ``"prose"``: plain English, possibly with bare formula fragments (``A_sh > 0 for k > 0``).

Both renderers use the same classification, the same macro table (:data:`PAPER_MACROS`, written once:
the LaTeX preamble defines the macros, the Markdown renderer expands them because a code-hosting site's
MathJax does not know them) and the same neutralisation of ``\\label``/``\\eqref``/``\\ref``/``\\cite``,
which point into the paper, not into the report.

Whether a field can be typeset as it is, is :mod:`verify.render.tex.check`'s question.

Paper: the preamble of paper.tex (its macros ``\\R \\M \\Ash \\EE \\norm ...``).
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

FieldKind = Literal["empty", "math", "latex", "prose"]


@dataclass(frozen=True)
class Macro:
    """A macro of the paper: ``\\name`` with ``nargs`` brace arguments expanding to ``body`` (``#1``...).

    ``operator`` marks a ``\\DeclareMathOperator`` (typeset upright with operator spacing).
    """

    name: str
    nargs: int
    body: str
    operator: bool = False


#: the paper's macros (paper.tex, lines 26-48), plus the few from packages a code-hosting site lacks
#: (mathtools' colon-equals, dsfont's \mathds); the LaTeX preamble defines the first group itself
PAPER_MACROS: tuple[Macro, ...] = (
    Macro("field", 1, r"\mathbb{#1}"),
    Macro("R", 0, r"\mathbb{R}"),
    Macro("B", 0, r"\mathbb{B}"),
    Macro("A", 0, r"\mathbb{A}"),
    Macro("Id", 0, r"\mathbb{I}"),
    Macro("V", 0, r"\mathbb{V}"),
    Macro("M", 0, r"\mathbb{M}"),
    Macro("EE", 0, r"\mathcal{E}"),
    Macro("VV", 0, r"\mathcal{V}"),
    Macro("diag", 0, "diag", operator=True),
    Macro("tr", 0, "tr", operator=True),
    # braced (unlike the paper), so that x_\Ash is not a double subscript
    Macro("sh", 1, r"{{#1}_\mathrm{sh}}"),
    Macro("Ash", 0, r"{{\mathbb{A}}_\mathrm{sh}}"),
    Macro("abs", 1, r"\left\lvert#1\right\rvert"),
    Macro("norm", 1, r"\left\lVert#1\right\rVert"),
    Macro("scal", 2, r"\left\langle #1,#2\right\rangle"),
    Macro("dd", 0, r"\mathop{}\!\mathrm{d}"),
)
#: package macros that only the Markdown renderer replaces (LaTeX loads mathtools / dsfont or a stand-in)
PACKAGE_MACROS: tuple[Macro, ...] = (
    Macro("coloneqq", 0, r"\mathrel{:=}"),
    Macro("eqqcolon", 0, r"\mathrel{=:}"),
    Macro("mathds", 1, r"\mathbb{#1}"),
    Macro("tfrac", 2, r"\frac{#1}{#2}"),
)

#: English function words: one of them at depth 0 outside \text{...} makes a field prose
_STOPWORDS = frozenset("""
a an the and or not no of for to in on at by with from as is are be been being was were has have had
if then else when where which that this these those such there exists exist every each all any some
holds hold true false so since because but only than under over into onto per via must should may
can cannot it its we our one two both using used use case cases otherwise unless while between
""".split())
#: names that are math even when long (sympy prints functions as \operatorname{atan}; bare ones too)
_MATH_WORDS = frozenset("""
sin cos tan cot sec csc sinh cosh tanh arcsin arccos arctan atan asin acos exp log ln sqrt max min
sup inf lim limsup liminf det diag tr sign sgn mod ker dim arg deg gcd lcm erf atan2
""".split())
#: commands whose brace argument is text (its words do not make the field prose)
_TEXT_COMMANDS = ("text", "mathrm", "operatorname", "mathtt", "textrm", "mbox", "texttt", "textup",
                  "textit", "textbf", "mathit", "mathbf", "mathsf", "label", "eqref", "ref", "cite", "begin", "end")

# ------------------------------------------------------------------ scanning helpers


#: a control sequence's backslash: not itself escaped (``\\\\end`` is a line break, then "end")
CONTROL_SEQUENCE = r"(?<!\\)(?:\\\\)*\\"


def skip_group(text: str, start: int) -> int:
    """Index just past the brace group opening at ``text[start] == '{'`` (or past one token)."""
    if start >= len(text):
        return start
    if text[start] != "{":
        if text[start] == "\\":
            m = re.match(r"\\([A-Za-z]+|.)", text[start:])
            return start + (m.end() if m else 1)
        return start + 1
    depth = 0
    for j in range(start, len(text)):
        if text[j] in "{}" and unescaped(text, j):
            depth += 1 if text[j] == "{" else -1
            if depth == 0:
                return j + 1
    return len(text)


def unescaped(text: str, i: int) -> bool:
    """True when text[i] is not preceded by an odd number of backslashes."""
    n = 0
    while i - n - 1 >= 0 and text[i - n - 1] == "\\":
        n += 1
    return n % 2 == 0


def math_pieces(text: str) -> list[tuple[bool, str]] | None:
    """``text`` cut at its unescaped ``$`` (:func:`dollar_positions`) into alternating pieces, text
    first: ``[(False, text), (True, math), ..., (False, text)]``; None when the dollars do not pair.
    The one place the renderers split prose into text and inline math."""
    positions = dollar_positions(text)
    if len(positions) % 2:
        return None
    bounds = [-1, *positions, len(text)]
    return [(k % 2 == 1, text[bounds[k] + 1:bounds[k + 1]]) for k in range(len(bounds) - 1)]


def dollar_positions(text: str) -> list[int]:
    """Positions of unescaped ``$`` at brace depth 0 (``$`` inside ``\\text{...}`` belongs to math)."""
    out, depth = [], 0
    for i, ch in enumerate(text):
        if not unescaped(text, i):
            continue
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth = max(depth - 1, 0)
        elif ch == "$" and depth == 0:
            out.append(i)
    return out


def braces_balanced(text: str) -> bool:
    """Unescaped braces balance, ``\\left``/``\\right`` and ``\\begin``/``\\end`` pair up."""
    depth = 0
    for i, ch in enumerate(text):
        if ch in "{}" and unescaped(text, i):
            depth += 1 if ch == "{" else -1
            if depth < 0:
                return False
    if depth:
        return False
    depth = 0
    for m in re.finditer(CONTROL_SEQUENCE + r"(left|right)(?![A-Za-z])", text):
        depth += 1 if m.group(1) == "left" else -1
        if depth < 0:
            return False
    if depth:
        return False
    stack = []
    for m in re.finditer(CONTROL_SEQUENCE + r"(begin|end)\{([^}]*)\}", text):
        if m.group(1) == "begin":
            stack.append(m.group(2))
        elif not stack or stack.pop() != m.group(2):
            return False
    return not stack


def _strip_text_groups(text: str) -> str:
    """The text with the arguments of text-like commands and every command name removed."""
    out, i = [], 0
    pattern = re.compile(r"\\(" + "|".join(_TEXT_COMMANDS) + r")(?![A-Za-z])\*?\s*(\[[^\]]*\])?")
    while i < len(text):
        m = pattern.match(text, i)
        if m:
            i = skip_group(text, m.end())
            out.append(" ")
            continue
        m = re.match(r"\\[A-Za-z]+", text[i:])
        if m:
            i += m.end()
            out.append(" ")
            continue
        out.append(text[i])
        i += 1
    return "".join(out)


def english_words(text: str) -> list[str]:
    """Plain-English words of a field, outside commands and text groups (``\\text{for}`` in a sympy
    Piecewise is math): function words, and lowercase words of 5+ letters that are not math names when
    there are two of them or they are the whole field (a lone ``zstar`` is a sympy symbol name)."""
    bare = _strip_text_groups(text)
    words = re.findall(r"(?<![A-Za-z_^\\])[A-Za-z]+(?![A-Za-z])", bare)
    stop = [w for w in words if w.lower() in _STOPWORDS and len(w) > 1]
    long = [w for w in words if len(w) >= 5 and w.islower() and w not in _MATH_WORDS]
    if stop or len(long) >= 2 or (long and text.strip() == long[0]):
        return [w for w in words if w in stop or w in long]
    return []


def classify(text: str) -> FieldKind:
    """What a field is: ``empty``, ``latex`` (text with ``$...$``), ``math`` or ``prose``."""
    s = text.strip()
    if not s:
        return "empty"
    if dollar_positions(s) or "\\(" in s:
        return "latex"
    if english_words(s):  # a sentence of the paper with references but no formula is LaTeX text too
        return "latex" if re.search(r"\\(?:eq|auto|c|C)?ref\{|\\cite|~", s) else "prose"
    return "math"


# ------------------------------------------------------------------ references into the paper


def neutralise_refs(text: str, ref: Callable[[str], str], cite: Callable[[str, str], str]) -> str:
    """Drop ``\\label{..}``; replace ``\\eqref{x}``, ``\\ref{x}`` by ``ref("(x)")``/``ref("x")`` and
    ``\\cite[opt]{k}`` by ``cite(k, opt)``: the report has none of the paper's labels."""
    text = re.sub(r"\\label\{[^}]*\}", "", text)
    text = re.sub(r"\\eqref\{([^}]*)\}", lambda m: ref(f"({m.group(1)})"), text)
    text = re.sub(r"\\(?:auto|c|C)?ref\{([^}]*)\}", lambda m: ref(m.group(1)), text)
    return re.sub(r"\\cite(?:\[([^\]]*)\])?\{([^}]*)\}", lambda m: cite(m.group(2), m.group(1) or ""), text)


# ------------------------------------------------------------------ macro expansion (for Markdown)


def expand_macros(text: str, macros: tuple[Macro, ...] = PAPER_MACROS + PACKAGE_MACROS) -> str:
    """``text`` with each macro of ``macros`` replaced by its body (arguments substituted), repeatedly,
    so ``\\norm{\\Ash z}`` becomes plain amsmath that any MathJax renders."""
    table = {m.name: m for m in macros}
    pattern = re.compile(r"\\(" + "|".join(sorted(table, key=len, reverse=True)) + r")(?![A-Za-z])\s*")
    for _ in range(10):  # nesting depth of the paper's macros is at most 2; 10 bounds a cycle
        out, i, changed = [], 0, False
        while i < len(text):
            m = pattern.match(text, i) if text[i] == "\\" and unescaped(text, i) else None
            if not m:
                out.append(text[i])
                i += 1
                continue
            macro, j, args = table[m.group(1)], m.end(), []
            for _arg in range(macro.nargs):
                while j < len(text) and text[j] == " ":
                    j += 1
                end = skip_group(text, j)
                arg = text[j:end]
                args.append(arg[1:-1] if arg.startswith("{") and arg.endswith("}") else arg)
                j = end
            body = rf"\operatorname{{{macro.body}}}" if macro.operator else macro.body
            body = re.sub(r"(\\[A-Za-z]+)#", r"\1 #", body)  # \lVert#1 must not become \lVertv
            for k, arg in enumerate(args, start=1):
                body = body.replace(f"#{k}", arg)
            # braces keep the expansion one atom: \Ash_{ij} must not become a double subscript
            out.append("{" + body + "}")
            i, changed = j, True
        text = "".join(out)
        if not changed:
            break
    return text


# ------------------------------------------------------------------ unicode to LaTeX

#: non-ASCII characters results may contain, as math commands (used as \ensuremath{...} or in $...$)
UNICODE_MATH = {
    "≤": r"\leq", "≥": r"\geq", "≠": r"\neq", "≈": r"\approx", "±": r"\pm", "∓": r"\mp", "×": r"\times",
    "·": r"\cdot", "∞": r"\infty", "→": r"\to", "←": r"\leftarrow", "⇒": r"\Rightarrow", "⇔": r"\Leftrightarrow",
    "∈": r"\in", "∉": r"\notin", "⊂": r"\subset", "⊆": r"\subseteq", "∀": r"\forall", "∃": r"\exists",
    "∑": r"\sum", "∫": r"\int", "√": r"\surd", "∂": r"\partial", "∇": r"\nabla", "‖": r"\|", "⟨": r"\langle",
    "⟩": r"\rangle", "°": r"^\circ", "²": r"^2", "³": r"^3", "½": r"\tfrac12", "ℝ": r"\mathbb{R}",
    "α": r"\alpha", "β": r"\beta", "γ": r"\gamma", "δ": r"\delta", "ε": r"\varepsilon", "ζ": r"\zeta",
    "η": r"\eta", "θ": r"\theta", "κ": r"\kappa", "λ": r"\lambda", "μ": r"\mu", "µ": r"\mu", "ν": r"\nu",
    "ξ": r"\xi", "π": r"\pi", "ρ": r"\rho", "σ": r"\sigma", "τ": r"\tau", "φ": r"\varphi", "χ": r"\chi",
    "ψ": r"\psi", "ω": r"\omega", "Γ": r"\Gamma", "Δ": r"\Delta", "Θ": r"\Theta", "Λ": r"\Lambda",
    "Ξ": r"\Xi", "Π": r"\Pi", "Σ": r"\Sigma", "Φ": r"\Phi", "Ψ": r"\Psi", "Ω": r"\Omega", "−": "-",
}
#: non-ASCII text characters as LaTeX text commands
UNICODE_TEXT = {
    "–": "--", "—": "---", "‘": "`", "’": "'", "“": "``", "”": "''", "…": r"\dots{}", "\u00a0": "~",
    "ß": r"\ss{}", "æ": r"\ae{}", "Æ": r"\AE{}", "ø": r"\o{}", "Ø": r"\O{}", "œ": r"\oe{}", "Œ": r"\OE{}",
    "å": r"\aa{}", "Å": r"\AA{}", "ł": r"\l{}", "Ł": r"\L{}", "ı": r"\i{}",
}
#: combining marks NFD produces, as text-mode accent commands of OT1
_ACCENTS = {"\u0301": "'", "\u0300": "`", "\u0302": "^", "\u0308": '"', "\u0303": "~", "\u0327": "c",
            "\u030c": "v", "\u030a": "r", "\u0304": "=", "\u0306": "u", "\u030b": "H", "\u0307": "."}


def ascii_latex(text: str, *, math_wrap: Callable[[str], str],
                text_wrap: Callable[[str], str] = lambda word: word) -> str:
    """``text`` in pure ASCII: accented letters as accent commands, known symbols via ``math_wrap``
    (``$..$`` in text, plain in math, ``\\ensuremath{..}`` when the mode is unknown), text-only commands
    (accents, ``\\ss``) via ``text_wrap`` (``\\text{..}`` in math), others as ``?``:
    the .tex then compiles whatever input encoding a TeX installation defaults to."""
    out = []
    for ch in text:
        if ord(ch) < 128:
            out.append(ch)
        elif ch in UNICODE_MATH:
            out.append(math_wrap(UNICODE_MATH[ch]))
        elif ch in UNICODE_TEXT:
            out.append(text_wrap(UNICODE_TEXT[ch]))
        else:
            base, *marks = unicodedata.normalize("NFD", ch)
            if ord(base) < 128 and marks and all(m in _ACCENTS for m in marks):
                word = base
                for mark in marks:
                    word = f"\\{_ACCENTS[mark]}{{{word}}}"
                out.append(text_wrap(word))
            else:
                out.append("?")
    return "".join(out)
