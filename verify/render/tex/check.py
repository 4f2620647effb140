"""Whether a LaTeX field can be typeset on its own, so that one garbled field never breaks report.pdf.

Not a parser: heuristics for what breaks pdflatex in practice (unknown commands, ``$`` or ``&`` in the
wrong place, a script without argument, a double superscript, ``\\frac`` missing an argument, text
accents in math). A field that fails is shown verbatim by the LaTeX renderer. ``tests/test_latex.py``
compiles hundreds of random garbled fields to keep these honest.
"""

from __future__ import annotations

import re

from verify.render.tex.source import CONTROL_SEQUENCE, braces_balanced, dollar_positions, skip_group, unescaped

#: control symbols that are valid in math mode (the others, \' \` \" \~ \= \. \^, are text accents)
_MATH_CONTROL_SYMBOLS = set(",;:! {}|\\#$%&_>")


#: commands a formula may use: LaTeX, amsmath, amssymb, mathtools (what sympy.latex and the paper's
#: formulas use), the paper's macros and the ref stand-ins. A formula with any other command is shown
#: verbatim rather than risk breaking the document: an undefined command is an error in pdflatex.
KNOWN_MATH_COMMANDS = frozenset("""
alpha beta gamma delta epsilon varepsilon zeta eta theta vartheta iota kappa varkappa lambda mu nu xi
pi varpi rho varrho sigma varsigma tau upsilon phi varphi chi psi omega Gamma Delta Theta Lambda
Xi Pi Sigma Upsilon Phi Psi Omega aleph beth daleth gimel ell eth hbar hslash mho wp imath jmath
frac dfrac tfrac cfrac binom dbinom tbinom sqrt root left right middle big Big bigg Bigg bigl bigr Bigl Bigr
biggl biggr Biggl Biggr begin end text textrm textit textbf textup texttt textsf mbox mathrm mathit mathbf
mathsf mathtt mathcal mathbb mathfrak mathscr mathds boldsymbol bm operatorname mathop mathrel mathbin
mathord mathopen mathclose mathpunct displaystyle textstyle scriptstyle scriptscriptstyle limits nolimits
sum prod coprod int iint iiint iiiint oint bigcup bigcap bigoplus bigotimes bigvee bigwedge lim limsup
liminf sup inf max min det dim exp ker arg deg gcd hom lg ln log Pr sin cos tan cot sec csc arcsin arccos
arctan sinh cosh tanh coth bmod pmod mod diag tr hat widehat bar overline underline tilde widetilde dot
ddot dddot ddddot vec acute grave check breve mathring overset underset stackrel substack overbrace
underbrace xrightarrow xleftarrow cdot cdots ldots dots dotsc dotsb vdots ddots times div pm mp ast
star circ bullet oplus ominus otimes oslash odot dagger ddagger setminus cap cup sqcap sqcup vee wedge
veebar wr amalg triangle triangleleft triangleright leq le geq ge neq ne lt gt ll gg approx sim simeq
cong equiv propto prec succ preceq succeq subset supset subseteq supseteq sqsubseteq sqsupseteq in ni
notin mid nmid parallel perp models vdash dashv leqslant geqslant lesssim gtrsim coloneqq eqqcolon
to rightarrow leftarrow leftrightarrow Rightarrow Leftarrow Leftrightarrow longrightarrow longleftarrow
Longrightarrow Longleftarrow iff implies impliedby mapsto longmapsto uparrow downarrow updownarrow
nearrow searrow rightharpoonup infty partial nabla forall exists nexists neg lnot emptyset varnothing
Re Im prime angle top bot surd flat sharp natural langle rangle lfloor rfloor lceil rceil lvert rvert
lVert rVert vert Vert backslash quad qquad hspace kern mkern hphantom vphantom phantom nobreak
label eqref ref boxed color overleftarrow overrightarrow colon notag nonumber
R B A Id V M EE VV field sh Ash abs norm scal dd
""".split())
#: commands a LaTeX sentence's text parts may use
KNOWN_TEXT_COMMANDS = frozenset("""
emph textbf textit textup texttt textrm textsf textsc textsl mbox ensuremath dots ldots S P dag ddag
ss ae AE oe OE aa AA o O l L i j c v u H r t b d k quad qquad noindent label eqref ref cite mathrm
""".split())


def known_commands(tex: str, known: frozenset[str]) -> bool:
    """Whether every control word of ``tex`` is in ``known``."""
    return all(name in known for name in re.findall(r"(?<!\\)(?:\\\\)*\\([A-Za-z]+)", tex))


#: control symbols allowed in text parts: accents, escaped specials, spaces, the italic correction
_TEXT_CONTROL_SYMBOLS = set("'`^\"~=., &%#_{}$-/@!;:")
#: commands that cannot be the unbraced argument of ^ or _ (x^\text{a} is an error)
_NOT_A_SCRIPT = frozenset("left right middle begin end mbox text textrm textit textbf textup texttt".split())


def _tokens(tex: str) -> list[str]:
    """Math tokens: control sequences, brace groups (whole), single characters; spaces dropped."""
    out, i = [], 0
    while i < len(tex):
        ch = tex[i]
        if ch == "\\":
            m = re.match(r"\\([A-Za-z]+|.?)", tex[i:], flags=re.S)
            out.append(m.group(0))
            i += m.end()
        elif ch == "{":
            j = skip_group(tex, i)
            out.append(tex[i:j])
            i = j
        elif ch.isspace():
            i += 1
        else:
            out.append(ch)
            i += 1
    return out


def _scripts_ok(tex: str) -> bool:
    """No nucleus gets two superscripts (x^a^b, x^2') or two subscripts, and every ^ or _ has an
    argument that can stand unbraced; brace groups are checked recursively."""
    tokens = _tokens(tex)
    sup = sub = False
    i = 0
    while i < len(tokens):
        tok = tokens[i]
        if tok in ("^", "_"):
            if i + 1 >= len(tokens):
                return False
            arg = tokens[i + 1]
            if arg in ("^", "_", "'", "&", "~", "}") or arg == "\\\\":
                return False
            if arg.startswith("\\") and (not arg[1:].isalpha() or arg[1:] in _NOT_A_SCRIPT):
                return False
            if tok == "^":
                if sup:
                    return False
                sup = True
            else:
                if sub:
                    return False
                sub = True
            if arg.startswith("{") and not _scripts_ok(arg[1:-1]):
                return False
            i += 2
            continue
        if tok == "'":
            if sup:  # x^2' is a double superscript; x'^2 is fine (TeX merges the prime)
                return False
            i += 1
            continue
        if tok.startswith("{") and not _scripts_ok(tok[1:-1]):
            return False
        sup = sub = False  # a new nucleus
        i += 1
    return True


def text_symbols_ok(tex: str) -> bool:
    """Only text-safe control symbols (no \\\\, \\[, \\( in text)."""
    return all(sym in _TEXT_CONTROL_SYMBOLS for sym in re.findall(CONTROL_SEQUENCE + r"([^A-Za-z])", tex))


def plausible_text(tex: str) -> bool:
    """Whether a text-mode LaTeX fragment (the argument of ``\\text``, a sentence's text part) can be
    typeset: balanced, known text commands, ``$...$`` parts plausible math."""
    positions = dollar_positions(tex)
    if len(positions) % 2 or not braces_balanced(tex):
        return False
    bounds = [-1] + positions + [len(tex)]
    for k in range(len(bounds) - 1):
        piece = tex[bounds[k] + 1:bounds[k + 1]]
        if k % 2 and not plausible_math(piece):
            return False
        if not k % 2 and (not known_commands(piece, KNOWN_TEXT_COMMANDS) or not text_symbols_ok(piece)
                          or re.search(r"(?<!\\)[&#%^_]", piece)):
            return False
    return True


def plausible_math(tex: str) -> bool:
    """Whether ``tex`` can be typeset in math mode on its own: balanced (:func:`braces_balanced`),
    only known commands (:data:`KNOWN_MATH_COMMANDS`), ``\\text`` arguments plausible text, no ``$``
    ``#`` ``%`` outside them, scripts with arguments and no double scripts, ``\\frac`` with its two
    arguments, ``&`` and ``\\\\`` only inside an environment. Not a parser: a heuristic that keeps a
    garbled field from breaking the whole document (the renderer then shows it verbatim)."""
    if not braces_balanced(tex) or dollar_positions(tex):
        return False
    # \text{...} arguments are text: check them as such, then blank them out
    outer, i = [], 0
    for m in re.finditer(r"(?<!\\)\\(?:text|textrm|textit|textbf|textup|texttt|mbox)\s*(?=\{)", tex):
        if m.start() < i:
            continue
        end = skip_group(tex, m.end())
        if not plausible_text(tex[m.end() + 1:end - 1]):
            return False
        outer.append(tex[i:m.start()] + r"\text{}")
        i = end
    tex = "".join(outer) + tex[i:]
    if not known_commands(tex, KNOWN_MATH_COMMANDS):
        return False
    if any(ch == "$" and unescaped(tex, i) for i, ch in enumerate(tex)):  # math inside math
        return False
    if any(ch in "#%" and unescaped(tex, i) for i, ch in enumerate(tex)):
        return False
    if not _scripts_ok(tex):
        return False
    symbols = re.findall(r"(?<!\\)(?:\\\\)*\\([^A-Za-z])", tex)
    if any(sym not in _MATH_CONTROL_SYMBOLS or sym in "[]()" for sym in symbols):
        return False
    if re.search(r"(?<!\\)(?:\\\\)*\\$", tex):  # a trailing backslash would escape the closing brace
        return False
    for m in re.finditer(CONTROL_SEQUENCE + r"(frac|dfrac|tfrac|binom|overset|underset|stackrel|scal)(?![A-Za-z])", tex):
        j = m.end()
        for _arg in range(2):  # two arguments, neither the end of the group
            while j < len(tex) and tex[j] == " ":
                j += 1
            if j >= len(tex) or tex[j] == "}":
                return False
            j = skip_group(tex, j)
    # & and \\ belong inside an environment (cases, matrix): blank the environments, look at the rest
    outside, depth, last = [], 0, 0
    for m in re.finditer(CONTROL_SEQUENCE + r"(begin|end)\{[^}]*\}", tex):
        if m.group(1) == "begin":
            if depth == 0:
                outside.append(tex[last:m.start()])
            depth += 1
        else:
            depth -= 1
            if depth == 0:
                last = m.end()
    outside.append(tex[last:] if depth == 0 else "")
    rest = " ".join(outside)
    if re.search(CONTROL_SEQUENCE + r"\\", rest) or any(ch == "&" and unescaped(rest, i) for i, ch in enumerate(rest)):
        return False
    return True
