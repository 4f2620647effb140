"""One claim of the paper as data: its label, kind, place, the statement as printed, what it uses.

Paper: every label of the paper (and the ``stmt:`` ids of its unlabelled claims).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Literal

import sympy as sp

from proofs_check.expressions import parse_statement
from proofs_check.results import Kind

#: the symbols a statement's formulas may use, with the assumptions the paper makes on them
SYMBOLS: dict[str, sp.Symbol] = {
    "j": sp.Symbol("j", integer=True, positive=True),       # an eigenvalue index, 1 <= j <= n-1
    "n": sp.Symbol("n", integer=True, positive=True),       # the number of blocks, n >= 2
    "k": sp.Symbol("k", positive=True),                     # the smallest eigenvalue of A_sh
    "m": sp.Symbol("m", positive=True),                     # the common mass m-bar (A6)
    "M": sp.Symbol("M", positive=True),                     # the total mass
    "C_f": sp.Symbol("C_f", nonnegative=True),              # the Lipschitz constant of f (A6)
    "mu_hat": sp.Symbol("mu_hat", positive=True),           # the constant of strong monotonicity (A4)
    "mu": sp.Symbol("mu", positive=True),
    "r": sp.Symbol("r", positive=True),                     # the barycentre rate r(t)
    "delta": sp.Symbol("delta", positive=True),
    "A": sp.Symbol("A", positive=True),                     # ex:resonance's amplitude
    "alpha": sp.Symbol("alpha", positive=True),
    "omega": sp.Symbol("omega", positive=True),
    "t": sp.Symbol("t", real=True),
    "s": sp.Symbol("s", real=True),
    "c2": sp.Symbol("c_2", positive=True),
    "u": sp.Symbol("u", real=True),
    # Section 4's two solutions (z, v), (zeta, w): the squared norms and inner products E and psi are made of
    "nv": sp.Symbol(r"\|v-w\|^2", nonnegative=True),
    "nv_M": sp.Symbol(r"\|v-w\|_{\mathbb{M}}^2", nonnegative=True),
    "nz_A": sp.Symbol(r"\|z-\zeta\|_{\mathbb{A}_{sh}}^2", nonnegative=True),
    "ip_Mdv": sp.Symbol(r"\langle\mathbb{M}(\dot v-\dot w),v-w\rangle", real=True),
    "ip_Adz": sp.Symbol(r"\langle\mathbb{A}_{sh}(z-\zeta),\dot z-\dot\zeta\rangle", real=True),
    "ip_F": sp.Symbol(r"\langle F(t,v)-F(t,w),v-w\rangle", real=True),
    "ip_PA": sp.Symbol(r"\langle P^\top\mathbb{A}_{sh}(z-\zeta),v-w\rangle", real=True),
    "m_i": sp.Symbol("m_i", positive=True),                 # the mass of block i (eq:conv_integral)
    "C_M": sp.Symbol(r"C_{\mathbb{M}}", positive=True),   # ||x||^2 >= C_M ||x||_M^2 (eq:dotEb)
    "dvdot_i": sp.Symbol(r"(\dot v_i-\dot w_i)", real=True),
    "dF_i": sp.Symbol(r"(F_i(v_i)-F_i(w_i))", real=True),
    "cpl_i": sp.Symbol(r"e_i^\top P^\top\mathbb{A}_{sh}(z-\zeta)", real=True),
    "Lambda_K": sp.Symbol(r"\Lambda_K", positive=True),    # the Lipschitz constant of F on K (A2)
    "epsilon": sp.Symbol(r"\epsilon", positive=True),
    "c": sp.Symbol("c", positive=True),                     # the bound on |z_i' - zeta_i'| (eq:integral_est)
    "d0": sp.Symbol(r"|z_i(t_h)-\zeta_i(t_h)|", positive=True),
    # Section 7: eq:z_second_order's rows, eq:dotV's lambda_min, eq:1card_bis's sum
    "f_i": sp.Symbol(r"f(t,\dot x_i)", real=True), "f_next": sp.Symbol(r"f(t,\dot x_{i+1})", real=True),
    "PPA_i": sp.Symbol(r"(PP^\top\mathbb{A}_{sh}(z-L))_i", real=True),
    "lambda_min": sp.Symbol(r"\lambda_{\min}", positive=True),   # the smallest eigenvalue of B
    "sum_f": sp.Symbol(r"\sum_i f(t,u+\dot\alpha_i)", real=True),
    "q": sp.Symbol("q", nonnegative=True),                  # a quadratic form <W x, x>, W SPD (a norm's square)
    "C0": sp.Symbol("C_0", positive=True),                  # the appendix's C_0 (energy at t_0)
    "Chat": sp.Symbol(r"\widehat{C}", positive=True),      # the appendix's C^ = C* ||l||_oo
    "t0": sp.Symbol("t_0", real=True),                      # the appendix's initial time
    "t0_tilde": sp.Symbol(r"\tilde{t}_0", nonnegative=True),  # lemma:stiff_dissip's entry time of K~
    # component i of the vectors of Sections 2, 3, 6 (a vector identity read row by row)
    "m_j": sp.Symbol("m_j", positive=True),
    "x_i": sp.Symbol("x_i", real=True), "x_j": sp.Symbol("x_j", real=True),
    "v_i": sp.Symbol("v_i", real=True), "v_next": sp.Symbol("v_{i+1}", real=True),
    "x_prev": sp.Symbol("x_{i-1}", real=True), "x_next": sp.Symbol("x_{i+1}", real=True),
    "L_i": sp.Symbol("L_i", real=True), "L_prev": sp.Symbol("L_{i-1}", real=True),   # the rest lengths L_i(t)
    "vdot_i": sp.Symbol(r"\dot v_i", real=True),
    "F_i": sp.Symbol("F_i", real=True),                     # F_i(t, v_i)
    "Ax_i": sp.Symbol(r"(\mathbb{A}x)_i", real=True),       # (A x)_i, A = P^T A_sh P
    "ell_i": sp.Symbol(r"\ell_i", real=True),               # l_i(t), l = P^T A_sh L
    "PtAz_i": sp.Symbol(r"(P^\top\mathbb{A}_{sh}z)_i", real=True),
    "mu_i": sp.Symbol(r"\mu_i", positive=True),             # the viscous coefficient mu_i(t)
    "g": sp.Symbol("g", real=True),                         # a translation Gamma_g
    # the two-block examples (ex:resonance, ex:linear): positions, velocities, friction forces, p(t)
    "x1": sp.Symbol("x_1", real=True), "x2": sp.Symbol("x_2", real=True),
    "v1": sp.Symbol(r"\dot x_1", real=True), "v2": sp.Symbol(r"\dot x_2", real=True),
    "F1": sp.Symbol("F_1", real=True), "F2": sp.Symbol("F_2", real=True), "p": sp.Symbol("p", real=True),
    "h": sp.Symbol("h", integer=True, nonnegative=True),    # the index of t_h, tau_h
    "t_h": sp.Symbol("t_h", positive=True),
    "V1": sp.Symbol("V_1", real=True), "V2": sp.Symbol("V_2", real=True),  # V_i = int_0^T v_i (eq:reconstruction)
    "R_t": sp.Symbol("R(t)", real=True), "R_s": sp.Symbol("R(s)", real=True),  # R(t) = int_0^t r (eq:linearsol)
    # the appendix's energy identity: <M x', x'>, <A x, x>, <F(t, x'), x'>, <l(t), x'>
    "qM": sp.Symbol(r"\langle\mathbb{M}\dot x,\dot x\rangle", nonnegative=True),
    "qA": sp.Symbol(r"\langle\mathbb{A}x,x\rangle", nonnegative=True),
    "Fv": sp.Symbol(r"\langle F,\dot x\rangle", real=True),
    "lv": sp.Symbol(r"\langle\ell,\dot x\rangle", real=True),
}

#: how a part is written: a formula, a relation symbol, or a list of names
PartKind = Literal["expression", "relation", "names"]
RELATIONS = ("<", "<=", ">", ">=", "=")


@dataclass(frozen=True)
class Part:
    """One checkable piece of a claim's statement, as the paper prints it.

    ``printed`` is an expression in the model files' safe syntax over ``symbols`` (kind
    "expression"), one of :data:`RELATIONS` (kind "relation"), or comma-separated names (kind
    "names", e.g. the solutions a conclusion speaks of); ``line`` is its line in the paper's source;
    ``corrected`` the verified correction where the claim is a misprint.
    """

    name: str
    printed: str
    symbols: tuple[str, ...] = ()
    line: int = 0
    corrected: str = ""
    kind: PartKind = "expression"

    def __post_init__(self) -> None:
        unknown = [x for x in self.symbols if x not in SYMBOLS]
        assert not unknown, f"part {self.name}: unknown symbols {unknown}"
        for text in (self.printed, self.corrected):
            if text:
                self.parse(text)  # a statement that does not parse is a bug in the registry

    def parse(self, text: str, *, where: str = "") -> sp.Expr | str | tuple[str, ...]:
        """``text`` read as this part: a sympy expression, a relation symbol, or a tuple of names.

        Raises ExpressionError (expressions) or ValueError (relations, names) naming ``where``.
        """
        where = where or self.name
        if self.kind == "relation":
            if text.strip() not in RELATIONS:
                raise ValueError(f"{where} = {text!r}: a relation must be one of {', '.join(RELATIONS)}")
            return text.strip()
        if self.kind == "names":
            names = tuple(x.strip() for x in text.split(",") if x.strip())
            if not names:
                raise ValueError(f"{where} = {text!r}: give comma-separated names")
            return names
        return parse_statement(text, {x: SYMBOLS[x] for x in self.symbols}, where=where)


@dataclass(frozen=True)
class Statement:
    """A claim of the paper, without its checks.

    ``printed`` quotes the paper's LaTeX; ``uses`` lists the ids of the claims its statement and proof
    rest on (the hypotheses among them are the statement's hypotheses); ``assumes`` names conditions
    the statement states that have no label of their own (e.g. "global Lipschitz"); ``predicts``
    says, for a result a model can satisfy, what it then predicts for that model (``verify model``).
    ``uses_only`` narrows a use to what is taken of the used claim: ``(("hyp:stiffbody", ("masses",
    "friction")),)`` says the equal blocks of (A6) are used, not its threshold; then a misprint of the used
    claim that lies in other parts (its parts with a correction) does not make this claim conditional on it.
    """

    id: str
    kind: Kind
    section: str
    title: str
    printed: str
    uses: tuple[str, ...] = ()
    uses_only: tuple[tuple[str, tuple[str, ...]], ...] = ()
    assumes: tuple[str, ...] = ()
    predicts: str = ""
    parts: tuple[Part, ...] = ()

    def part(self, name: str) -> Part:
        """The part called ``name`` (KeyError if the statement has none)."""
        for p in self.parts:
            if p.name == name:
                return p
        raise KeyError(f"{self.id} has no part {name!r}")


@dataclass(frozen=True)
class Judged:
    """The statement a check judges: a claim's parts, as printed or as a revision gives them.

    ``source`` is "paper", "corrected" (every part at its ``corrected`` value) or the path of a
    revision file; ``texts`` maps each part name to the text judged.
    """

    statement: Statement
    source: str = "paper"
    texts: Mapping[str, str] = field(default_factory=dict)

    def text(self, name: str) -> str:
        """The judged text of part ``name``."""
        return self.texts.get(name, self.statement.part(name).printed)

    def value(self, name: str):
        """The judged part, parsed (see :meth:`Part.parse`)."""
        return self.statement.part(name).parse(self.text(name), where=f"{self.statement.id}.{name}")

    def printed(self, name: str):
        """The part as the paper prints it, parsed."""
        return self.statement.part(name).parse(self.statement.part(name).printed)

    def corrected(self, name: str):
        """The part's verified correction, parsed (None where the paper's form is not a misprint)."""
        p = self.statement.part(name)
        return p.parse(p.corrected) if p.corrected else None

    def is_printed(self, name: str) -> bool:
        """True when the judged text of ``name`` is the paper's."""
        return self.text(name) == self.statement.part(name).printed

    def with_texts(self, source: str, texts: Mapping[str, str]) -> Judged:
        """This statement with some parts replaced (a revision, a mutant in a test)."""
        return Judged(self.statement, source, {**self.texts, **texts})
