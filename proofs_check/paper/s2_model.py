"""The claims of Section 2, "A model of rectilinear crawling locomotion" (sec:model), in the paper's order.

As data: ids, kinds, the statements as printed, what each uses.
"""

from proofs_check.paper.statement import Part, Statement
from proofs_check.results import Kind

SECTION = "2. A model of rectilinear crawling locomotion"

#: the symbols of a row of the Example after eq:Aenergy (A_sh = k I): x_{i-1}, x_i, x_{i+1}, L_{i-1}, L_i
KI_ROW = ("k", "x_prev", "x_i", "x_next", "L_prev", "L_i")

STATEMENTS: tuple[Statement, ...] = (
    Statement(
        id="eq:massmatrix", kind=Kind.DEFINITION, section=SECTION, title="The inertia matrix",
        printed=r"\mathbb{M}=\diag(m_1,m_2,\cdots, m_n),\quad \,m_i>0",
    ),
    Statement(
        id="stmt:norm-M", kind=Kind.DEFINITION, section=SECTION, title="The norm induced by the inertia matrix",
        printed=r"\norm{\cdot}_{\mathbb{M}}\coloneqq \langle{\mathbb{M}}\cdot, \cdot\rangle",
        uses=("eq:massmatrix",),
        # ||x||_M as a function of the quadratic form q = <M x, x>
        parts=(Part("norm", "q", ("q", "n"), line=174, corrected="sqrt(q)"),),
    ),
    Statement(
        id="eqcrawl", kind=Kind.EQUATION, section=SECTION, title="The equation of motion",
        printed=r"{\mathbb{M}}\ddot x+F(t,\dot x)+\nabla_x\EE(t,x)=0",
    ),
    Statement(
        id="hyp:A1", kind=Kind.HYPOTHESIS, section=SECTION, title="(A1) Caratheodory and periodic",
        printed=r"$F\colon \R\times \R^n\to\R^n$ is a Carathéodory function and is $T$-periodic in $t$",
    ),
    Statement(
        id="hyp:A2", kind=Kind.HYPOTHESIS, section=SECTION, title="(A2) Locally Lipschitz in v",
        printed=(r"$F(t,v)$ is locally Lipschitz continuous in $v$ uniformly in $t\in[0,T]$: for every compact "
                 r"$K\subset\R^n$ there is $\Lambda_K$ with $\norm{F(t,v)-F(t,w)}\leq \Lambda_K \norm{v-w}$"),
    ),
    Statement(
        id="hyp:A3", kind=Kind.HYPOTHESIS, section=SECTION, title="(A3) No force at rest",
        printed=r"$F_i(t,0)=0$ for every $t\in \R$ and $i=1,\dots,n$",
    ),
    Statement(
        id="hyp:A4", kind=Kind.HYPOTHESIS, section=SECTION, title="(A4) Strong monotonicity",
        printed=(r"there exists $\hat \mu>0$ such that $\langle F(t,v)-F(t,w),v-w\rangle\, \geq \hat \mu\norm{v-w}^2$ "
                 r"for every $(t,v,w) \in\R\times \R^n\times \R^n$"),
    ),
    Statement(
        id="hyp:A5", kind=Kind.HYPOTHESIS, section=SECTION, title="(A5) Elastic energy of the shape",
        printed=(r"$\EE(t,x)=\frac{1}{2}\norm{z-L(t)}_{\Ash}^2=\frac{1}{2}\norm{P x-L(t)}_{\Ash}^2$ with $\Ash$ "
                 r"symmetric positive-definite, $\norm{\cdot}_{\Ash}\coloneqq \langle{\Ash}\cdot, \cdot\rangle$, and "
                 r"$L$ $T$-periodic in $L^\infty([0,T])$"),
        # ||y||_{A_sh} as a function of the quadratic form q = <A_sh y, y>
        parts=(Part("norm", "q", ("q", "n"), line=226, corrected="sqrt(q)"),),
    ),
    Statement(
        id="eq:Aenergy", kind=Kind.EQUATION, section=SECTION, title="Gradient of the elastic energy",
        printed=(r"\nabla_x\EE(t,x)=\A x -\ell(t) \qquad\text{where\, $\ell(t)= P^\top\Ash L(t)$}"
                 r"\quad(\A\coloneqq P^\top \Ash P \text{ positive semidefinite since it has rank } n-1)"),
        uses=("hyp:A5",),
        # row i of grad_x E, with A = P^T A_sh P and l = P^T A_sh L
        # and the Example after it (A_sh = k I): rows first (i = 1), interior and last (i = n) of A x and of l(t)
        parts=(Part("gradient", "Ax_i - ell_i", ("Ax_i", "ell_i"), line=233),
               Part("kI_Ax_first", "k*(x_i - x_next)", KI_ROW, line=241),
               Part("kI_Ax_interior", "k*(-x_prev + 2*x_i - x_next)", KI_ROW, line=242),
               Part("kI_Ax_last", "k*(-x_prev + x_i)", KI_ROW, line=246),
               Part("kI_ell_first", "-k*L_i", KI_ROW, line=250),
               Part("kI_ell_interior", "k*(-L_i + L_prev)", KI_ROW, line=251),
               Part("kI_ell_last", "k*L_prev", KI_ROW, line=255)),
    ),
    Statement(
        id="th:glob_existence", kind=Kind.THEOREM, section=SECTION, title="Global forward existence",
        printed=(r"Assume (A1), (A2), (A3), (A5) and (A4$^*$). Fixed any $t_0\in\R$, the solutions of system "
                 r"\eqref{eqcrawl} are defined on $[t_0,+\infty)$."),
        uses=("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A5", "hyp:Dfric", "stmt:app-energy-identity", "stmt:app-gronwall"),
        predicts="solutions exist for all t >= 0",
    ),
    Statement(
        id="hyp:Dfric", kind=Kind.HYPOTHESIS, section=SECTION, title="(A4*) Dissipative friction",
        printed=r"$\langle F(t,v),v\rangle\, \geq 0$, for any $(t,v) \in\R\times \R^n$",
    ),
)
